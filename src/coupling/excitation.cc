#include "src/coupling/excitation.h"

#include "src/base/csv_table.h"
#include "src/base/errors.h"
#include "src/base/text.h"

#include <algorithm>
#include <cmath>

namespace graindamp
{
  namespace
  {
    // The largest force (N) of a pulse or of a record, and the latest time (s) of a record:
    // Simulation/End time's limit.
    constexpr double largest_force_N      = 1e9;
    constexpr double latest_record_time_s = 1e4;

    // A record's times are in [0, latest] and increase (the force acts from t = 0: a time
    // before it would put its impulse into the first step), and its forces, unless scaled,
    // are within the peak force's range.
    void
    check_record(const std::vector<double> &t,
                 const std::vector<double> &f,
                 const bool                 scaled,
                 const ParameterSection    &s,
                 const std::string         &file)
    {
      const std::string accepted =
        "a CSV file whose times are in [0, " + format_display(latest_record_time_s) +
        "] s and increase" +
        (scaled ? std::string() :
                  " and whose forces are in [-" + format_display(largest_force_N) + ", " +
                    format_display(largest_force_N) + "] N");
      for (std::size_t k = 0; k < t.size(); ++k)
        if (!(t[k] >= 0 && t[k] <= latest_record_time_s) || (k > 0 && !(t[k] > t[k - 1])) ||
            (!scaled && !(std::abs(f[k]) <= largest_force_N)))
          throw InputError(s.path("Shape"),
                           file,
                           accepted + " (data row " + std::to_string(k + 1) + " is " +
                             format_display(t[k]) + " s, " + format_display(f[k]) + " N)");
    }
  } // namespace

  void
  Excitation::declare_parameters(const ParameterSection &s)
  {
    s.declare("Shape",
              "half-sine",
              ValueSpec::text("half-sine, hann, none, or the path of a CSV file with "
                              "columns time_s,force_N"),
              "Time history of the force from t = 0 (a CSV record is linearly interpolated and "
              "zero outside its times).");
    s.declare("Peak force",
              "100",
              ValueSpec::real(-largest_force_N, largest_force_N, "N"),
              "Largest force of the half-sine or Hann pulse (or of a scaled CSV record); "
              "positive pushes the plate up.");
    s.declare("Scale to peak force",
              "false",
              ValueSpec::boolean(),
              "For a CSV record: true scales it so that its largest |force| is Peak force; "
              "false uses its force_N as it is (N).");
    s.declare("Duration",
              "0.0002",
              ValueSpec::positive("s", 10),
              "Duration T of the half-sine or Hann pulse.");
    s.declare("Position x",
              "center",
              ValueSpec::text("center or a number in [0, Length x] (m)"),
              "Where the force acts, x from the plate's corner at the origin.");
    s.declare("Position y",
              "center",
              ValueSpec::text("center or a number in [0, Length y] (m)"),
              "Where the force acts, y from the plate's corner at the origin.");
  }

  Excitation
  Excitation::parse_parameters(const ParameterSection &s,
                               const PlateDescription &plate,
                               const std::string      &scene_folder)
  {
    Excitation e;
    e.shape_      = s.get("Shape");
    e.peak_N_     = s.get_double("Peak force");
    e.duration_s_ = s.get_double("Duration");
    e.position_   = {plate_coordinate(s, "Position x", plate.length_x_m, "Plate/Length x"),
                     plate_coordinate(s, "Position y", plate.length_y_m, "Plate/Length y")};
    if (e.is_pulse() || e.shape_ == "none")
      return e;

    const CsvTable table =
      read_csv_table(e.shape_, scene_folder, s.path("Shape"), {"time_s", "force_N"});
    e.table_t_        = table.column(0);
    e.table_f_        = table.column(1);
    const bool scaled = s.get_bool("Scale to peak force");
    check_record(e.table_t_, e.table_f_, scaled, s, e.shape_);
    double largest = 0;
    for (const double f : e.table_f_)
      largest = std::max(largest, std::abs(f));
    if (largest == 0)
      throw InputError(s.path("Shape"), e.shape_, "a CSV file with a nonzero force");
    // f / largest first: peak / largest may overflow for a tiny record.
    if (scaled)
      for (auto &f : e.table_f_)
        f = f / largest * e.peak_N_;
    // The peak of the record as used: the force of largest magnitude, with its sign.
    e.peak_N_ =
      *std::max_element(e.table_f_.begin(), e.table_f_.end(), [](const double a, const double b) {
        return std::abs(a) < std::abs(b);
      });
    e.duration_s_ = e.table_t_.back();
    e.table_impulse_.assign(e.table_t_.size(), 0.0);
    for (std::size_t k = 1; k < e.table_t_.size(); ++k)
      e.table_impulse_[k] = e.table_impulse_[k - 1] + 0.5 * (e.table_f_[k - 1] + e.table_f_[k]) *
                                                        (e.table_t_[k] - e.table_t_[k - 1]);
    return e;
  }

  double
  Excitation::force_N(const double t) const
  {
    if (shape_ == "none" || t < 0)
      return 0;
    if (shape_ == "half-sine")
      return t <= duration_s_ ? peak_N_ * std::sin(M_PI * t / duration_s_) : 0;
    if (shape_ == "hann")
      return t <= duration_s_ ? peak_N_ * std::pow(std::sin(M_PI * t / duration_s_), 2) : 0;
    if (t < table_t_.front() || t > table_t_.back())
      return 0;
    const auto   upper = std::upper_bound(table_t_.begin(), table_t_.end(), t);
    const size_t k     = std::min<size_t>(table_t_.size() - 1, upper - table_t_.begin());
    if (k == 0)
      return table_f_[0];
    const double s = (t - table_t_[k - 1]) / (table_t_[k] - table_t_[k - 1]);
    return (1 - s) * table_f_[k - 1] + s * table_f_[k];
  }

  double
  Excitation::impulse_N_s(const double t) const
  {
    // The integral of F from 0 to t, in closed form for the built-in shapes and exactly
    // for the piecewise-linear CSV record (trapezoids).
    if (shape_ == "none" || t <= 0)
      return 0;
    const double T = duration_s_, P = peak_N_;
    if (shape_ == "half-sine")
      return P * T / M_PI * (1 - std::cos(M_PI * std::min(t, T) / T));
    if (shape_ == "hann")
      {
        const double s = std::min(t, T);
        return P * (0.5 * s - T / (4 * M_PI) * std::sin(2 * M_PI * s / T));
      }
    if (t <= table_t_.front())
      return 0;
    if (t >= table_t_.back())
      return table_impulse_.back();
    // The whole segments before t (cumulative trapezoids), then the part of t's segment.
    const std::size_t k = std::upper_bound(table_t_.begin(), table_t_.end(), t) - table_t_.begin();
    const double      s = (t - table_t_[k - 1]) / (table_t_[k] - table_t_[k - 1]);
    const double      f = (1 - s) * table_f_[k - 1] + s * table_f_[k]; // force_N(t), found here
    return table_impulse_[k - 1] + 0.5 * (table_f_[k - 1] + f) * (t - table_t_[k - 1]);
  }

  double
  Excitation::average_force_N(const double t0, const double t1) const
  {
    return (impulse_N_s(t1) - impulse_N_s(t0)) / (t1 - t0);
  }

  double
  Excitation::end_time_s() const
  {
    if (shape_ == "none")
      return 0;
    return table_t_.empty() ? duration_s_ : table_t_.back();
  }
} // namespace graindamp
