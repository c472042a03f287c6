// Points of the plate's plane located once, and loads at located points.
//
// Finding where a point lies (a grid cell and its interpolation weights, a finite element
// and its reference coordinates, the mode shapes' values there) is the expensive part of
// reading or loading a plate at a point. A backend's PlateModel::locate() does it once per
// step for a set of points and stores the result here; surface(), response() and the
// loads then reuse it. The contents are the backend's own: per point a flag (on the plate
// or not), `indices_per_point` integers and `values_per_point` reals, in flat arrays (a
// struct of arrays, no allocation once the arrays have grown).
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <ostream>
#include <vector>

namespace graindamp
{
  struct SurfacePoint
  {
    double x_m, y_m;
  };

  class LocatedPoints
  {
  public:
    // Empties the set and fixes the layout of the backend's data per point.
    void
    reset(int indices_per_point, int values_per_point);
    // Appends a point; returns its position k. The backend then fills index(k, .) and
    // value(k, .) (or leaves it off the plate).
    std::size_t
    append(const SurfacePoint &point, bool on_plate);
    // Appends point k of `other` (same layout), with its located data.
    void
    append_copy(const LocatedPoints &other, std::size_t k);
    // Replaces point j by point k of `other` (same layout), with its located data.
    void
    assign_copy(std::size_t j, const LocatedPoints &other, std::size_t k);
    // The leading part of point k's indices and values that the backend filled (all of
    // them unless it says less): a copy of the point moves only that part.
    void
    set_filled(const std::size_t k, const int indices, const int values)
    {
      filled_[k] = {indices, values};
    }

    std::size_t
    size() const
    {
      return size_;
    }
    const SurfacePoint &
    point(const std::size_t k) const
    {
      return points_[k];
    }
    bool
    on_plate(const std::size_t k) const
    {
      return on_plate_[k] != 0;
    }
    int
    indices_per_point() const
    {
      return indices_per_point_;
    }
    int
    values_per_point() const
    {
      return values_per_point_;
    }

    int *
    indices(const std::size_t k)
    {
      return index_data_.data() + k * indices_per_point_;
    }
    const int *
    indices(const std::size_t k) const
    {
      return index_data_.data() + k * indices_per_point_;
    }
    double *
    values(const std::size_t k)
    {
      return value_data_.data() + k * values_per_point_;
    }
    const double *
    values(const std::size_t k) const
    {
      return value_data_.data() + k * values_per_point_;
    }

    // The points and their located data, bit for bit: a backend may take the set it filled
    // last as hints when it locates again into it (`modal` reuses the shape entries of the
    // same points), so a restarted run must find the same set there.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

  private:
    void
    grow(); // doubles the room, keeping the contents

    int                        indices_per_point_ = 0, values_per_point_ = 0;
    std::size_t                size_ = 0; // the arrays hold room for more: they never shrink
    std::vector<SurfacePoint>  points_;
    std::vector<unsigned char> on_plate_;
    std::vector<int>           index_data_;
    std::vector<double>        value_data_;
    struct Filled
    {
      int indices, values;
    };
    std::vector<Filled> filled_;
  };

  // Who applies a load: a contact of the DEM or the hammer (the backend reports the
  // hammer's work apart from the contacts').
  enum class LoadSource : unsigned char
  {
    contact,
    hammer
  };

  // Vertical point loads (N, +z up) on the plate over one plate step, at located points.
  // A load may carry its first moments about its point, sum F dx and sum F dy (N m): the
  // loads a contact applied at small offsets (dx, dy) from the point, to first order: through
  // a SurfacePatch (plate_model.h) within its reach, and on a tilted surface, whose contact
  // point stands off the particle's centre (src/dem/floor_contacts.cc).
  class PlateLoads
  {
  public:
    PlateLoads();
    // A copy is another set: it gets a serial of its own.
    PlateLoads(const PlateLoads &other);
    PlateLoads &
    operator=(const PlateLoads &other);
    // Exchanges the two sets, each keeping its loads' serial: the same sets under the other
    // name, without a copy.
    void
    swap(PlateLoads &other) noexcept;

    // Empties the set; it is then a new set (serial()).
    void
    clear();
    // A number that no other set, nor this one before its last clear(), has had: whoever
    // keeps indices into a set (the DEM its patches' loads) knows by it whether they are
    // still its.
    std::uint64_t
    serial() const
    {
      return serial_;
    }
    // A load at point k of `at` (located by this plate); returns its index in the set.
    std::size_t
    add(const LocatedPoints &at,
        std::size_t          k,
        double               force_N,
        LoadSource           source,
        double               moment_x_N_m = 0,
        double               moment_y_N_m = 0);
    // Appends every load of `other` (located by the same plate), times `factor`.
    void
    add_scaled(const PlateLoads &other, double factor);
    // Adds to load j (the same point).
    void
    accumulate(const std::size_t j,
               const double      force_N,
               const double      moment_x_N_m,
               const double      moment_y_N_m)
    {
      force_[j] += force_N, moment_x_[j] += moment_x_N_m, moment_y_[j] += moment_y_N_m;
    }

    std::size_t
    size() const
    {
      return force_.size();
    }
    const LocatedPoints &
    where() const
    {
      return where_;
    }
    double
    force_N(const std::size_t k) const
    {
      return force_[k];
    }
    LoadSource
    source(const std::size_t k) const
    {
      return source_[k];
    }
    // The sum of the forces at points on the plate (N), in the set's order: of every load,
    // or of those from `source`.
    double
    total_force_N(std::optional<LoadSource> source = std::nullopt) const;
    double
    moment_x_N_m(const std::size_t k) const
    {
      return moment_x_[k];
    }
    double
    moment_y_N_m(const std::size_t k) const
    {
      return moment_y_[k];
    }

    // The loads and their points, bit for bit.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

  private:
    LocatedPoints           where_;
    std::vector<double>     force_, moment_x_, moment_y_;
    std::vector<LoadSource> source_;
    std::uint64_t           serial_;
  };
} // namespace graindamp
