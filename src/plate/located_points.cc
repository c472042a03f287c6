#include "src/plate/located_points.h"

#include "src/base/binary_io.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <utility>

namespace graindamp
{
  void
  LocatedPoints::reset(const int indices_per_point, const int values_per_point)
  {
    if (indices_per_point != indices_per_point_ || values_per_point != values_per_point_)
      {
        points_.clear(), on_plate_.clear(), index_data_.clear(), value_data_.clear();
        indices_per_point_ = indices_per_point;
        values_per_point_  = values_per_point;
      }
    size_ = 0;
  }

  void
  LocatedPoints::grow()
  {
    const std::size_t room = std::max<std::size_t>(16, 2 * points_.size());
    points_.resize(room);
    on_plate_.resize(room);
    filled_.resize(room);
    index_data_.resize(room * indices_per_point_);
    value_data_.resize(room * values_per_point_);
  }

  std::size_t
  LocatedPoints::append(const SurfacePoint &point, const bool on_plate)
  {
    const std::size_t k = size_++;
    if (k == points_.size())
      grow();
    points_[k]   = point;
    on_plate_[k] = on_plate ? 1 : 0;
    filled_[k]   = {indices_per_point_, values_per_point_};
    return k;
  }

  void
  LocatedPoints::append_copy(const LocatedPoints &other, const std::size_t k)
  {
    assign_copy(append(other.point(k), other.on_plate(k)), other, k);
  }

  void
  LocatedPoints::assign_copy(const std::size_t j, const LocatedPoints &other, const std::size_t k)
  {
    points_[j]          = other.point(k);
    on_plate_[j]        = other.on_plate(k) ? 1 : 0;
    const Filled filled = other.filled_[k];
    filled_[j]          = filled;
    std::copy_n(other.indices(k), filled.indices, indices(j));
    std::copy_n(other.values(k), filled.values, values(j));
  }

  void
  LocatedPoints::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "located");
    binary::write(out, indices_per_point_);
    binary::write(out, values_per_point_);
    binary::write(out, size_);
    out.write(reinterpret_cast<const char *>(points_.data()), size_ * sizeof(SurfacePoint));
    out.write(reinterpret_cast<const char *>(on_plate_.data()), size_);
    out.write(reinterpret_cast<const char *>(index_data_.data()),
              size_ * indices_per_point_ * sizeof(int));
    out.write(reinterpret_cast<const char *>(value_data_.data()),
              size_ * values_per_point_ * sizeof(double));
  }

  void
  LocatedPoints::load_state(std::istream &in)
  {
    binary::expect_tag(in, "located");
    const int indices = binary::read<int>(in), values = binary::read<int>(in);
    if (indices < 0 || values < 0 || indices > 256 || values > 1024)
      throw std::runtime_error("state file: a located set of another layout");
    reset(indices, values);
    const std::size_t n = binary::read<std::size_t>(in);
    while (points_.size() < n)
      grow();
    size_ = n;
    std::fill_n(filled_.begin(), n, Filled{indices_per_point_, values_per_point_});
    in.read(reinterpret_cast<char *>(points_.data()), n * sizeof(SurfacePoint));
    in.read(reinterpret_cast<char *>(on_plate_.data()), n);
    in.read(reinterpret_cast<char *>(index_data_.data()), n * indices_per_point_ * sizeof(int));
    in.read(reinterpret_cast<char *>(value_data_.data()), n * values_per_point_ * sizeof(double));
    if (!in)
      throw std::runtime_error("state file ends early");
  }

  namespace
  {
    std::uint64_t
    next_serial()
    {
      static std::atomic<std::uint64_t> count{0};
      return ++count;
    }
  } // namespace

  PlateLoads::PlateLoads()
    : serial_(next_serial())
  {}

  PlateLoads::PlateLoads(const PlateLoads &other)
    : where_(other.where_)
    , force_(other.force_)
    , moment_x_(other.moment_x_)
    , moment_y_(other.moment_y_)
    , source_(other.source_)
    , serial_(next_serial())
  {}

  PlateLoads &
  PlateLoads::operator=(const PlateLoads &other)
  {
    if (this != &other)
      {
        where_    = other.where_;
        force_    = other.force_;
        moment_x_ = other.moment_x_;
        moment_y_ = other.moment_y_;
        source_   = other.source_;
        serial_   = next_serial();
      }
    return *this;
  }

  void
  PlateLoads::swap(PlateLoads &other) noexcept
  {
    std::swap(where_, other.where_);
    force_.swap(other.force_), moment_x_.swap(other.moment_x_), moment_y_.swap(other.moment_y_);
    source_.swap(other.source_);
    std::swap(serial_, other.serial_);
  }

  void
  PlateLoads::clear()
  {
    where_.reset(where_.indices_per_point(), where_.values_per_point());
    force_.clear(), moment_x_.clear(), moment_y_.clear();
    source_.clear();
    serial_ = next_serial();
  }

  void
  PlateLoads::add_scaled(const PlateLoads &other, const double factor)
  {
    for (std::size_t k = 0; k < other.size(); ++k)
      add(other.where(),
          k,
          factor * other.force_N(k),
          other.source(k),
          factor * other.moment_x_N_m(k),
          factor * other.moment_y_N_m(k));
  }

  double
  PlateLoads::total_force_N(const std::optional<LoadSource> source) const
  {
    double total = 0;
    for (std::size_t k = 0; k < size(); ++k)
      total += (!source || source_[k] == *source) && where_.on_plate(k) ? force_[k] : 0;
    return total;
  }

  void
  PlateLoads::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "loads");
    where_.save_state(out);
    for (const std::vector<double> *v : {&force_, &moment_x_, &moment_y_})
      binary::write_vector(out, *v);
    binary::write_vector(out, source_);
  }

  void
  PlateLoads::load_state(std::istream &in)
  {
    binary::expect_tag(in, "loads");
    where_.load_state(in);
    for (std::vector<double> *v : {&force_, &moment_x_, &moment_y_})
      binary::read_vector(in, *v);
    binary::read_vector(in, source_);
    if (force_.size() != where_.size() || moment_x_.size() != where_.size() ||
        moment_y_.size() != where_.size() || source_.size() != where_.size())
      throw std::runtime_error("state file: loads of another size than their points");
    serial_ = next_serial();
  }

  std::size_t
  PlateLoads::add(const LocatedPoints &at,
                  const std::size_t    k,
                  const double         force_N,
                  const LoadSource     source,
                  const double         moment_x_N_m,
                  const double         moment_y_N_m)
  {
    if (where_.size() == 0)
      where_.reset(at.indices_per_point(), at.values_per_point());
    where_.append_copy(at, k);
    force_.push_back(force_N);
    moment_x_.push_back(moment_x_N_m);
    moment_y_.push_back(moment_y_N_m);
    source_.push_back(source);
    return force_.size() - 1;
  }
} // namespace graindamp
