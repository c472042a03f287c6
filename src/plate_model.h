// The plate interface: all that the DEM and the coupling driver know of a plate.
//
// A PlateModel is the structure the particles lie on. Its top surface is at
//   z = w(x, y, t) + h/2,
// with w the transverse displacement of the mid-surface, measured from the static
// equilibrium under the plate's own weight (the plate is linear, so its weight only
// shifts it). Backends: an explicit FDTD grid, a deal.II finite-element plate with an
// implicit integrator, a modal plate, a rigid (or shaker-driven) floor. They register by
// name (plate_registry.h) and are chosen with `Backend/Type`.
//
// Time levels. The model holds a current time t_n. One step:
//   1. surface(points)    state at t_n as a contact sees it: height, vertical velocity
//                         (the best estimate available explicitly at t_n) and slope;
//   2. advance(loads)     applies vertical point loads held over [t_n, t_n + dt] and
//                         moves to t_{n+1};
//   3. response(points)   displacement, velocity and acceleration at t_n, the start of
//                         the step just taken (an explicit scheme knows the acceleration
//                         at t_n only once t_{n+1} is computed).
// energies() refers to the state after the last advance().
#pragma once

#include "src/parameters.h"
#include "src/registry.h"

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  class JsonWriter;

  // The physical plate, from the scene's `Plate` section.
  struct PlateDescription
  {
    double length_x_m = 0.5, length_y_m = 0.5, thickness_m = 0.01;
    double youngs_modulus_Pa = 4.97e9, density_kg_m3 = 1150, poissons_ratio = 0.388;
    double mass_damping_1_s      = 0; // mu of the paper's Eq. (1)
    double stiffness_damping_s   = 0; // xi of the paper's Eq. (1)
    double corner_stiffness_N_m  = 0; // vertical spring at each corner; 0 = free corner
    double corner_damping_N_s_m  = 0; // dashpot beside each corner spring

    double flexural_rigidity_N_m() const; // D = E h^3 / (12 (1 - nu^2))
    double mass_per_area_kg_m2() const { return density_kg_m3 * thickness_m; }
    double mass_kg() const { return mass_per_area_kg_m2() * length_x_m * length_y_m; }
    bool   contains(double x, double y) const
    {
      return x >= 0 && x <= length_x_m && y >= 0 && y <= length_y_m;
    }

    static void             declare_parameters(const ParameterSection &section);
    static PlateDescription parse_parameters(const ParameterSection &section);
  };

  struct SurfacePoint
  {
    double x_m, y_m;
  };

  // A rectangle [x0, x1] x [y0, y1] of the plate's plane (m).
  struct SurfaceBox
  {
    double x0_m, x1_m, y0_m, y1_m;
  };

  // The top surface at a point, as a contact sees it at the current time.
  struct SurfaceState
  {
    double height_m;       // z of the top surface; -infinity outside the plate
    double velocity_m_s;   // vertical velocity of the surface
    double slope_x, slope_y; // dw/dx, dw/dy
  };

  struct PointLoad
  {
    double x_m, y_m, force_N; // vertical force on the plate, +z up
  };

  struct ResponseSample
  {
    double displacement_m, velocity_m_s, acceleration_m_s2;
  };

  // Energies of the plate (J). `dissipated_J` and `supplied_J` are cumulative since
  // reset_energy_accounts(); `supplied_J` is work done on the plate's environment by a
  // prescribed motion (a shaker floor), which enters the coupled system as input.
  struct PlateEnergies
  {
    double kinetic_J = 0, strain_J = 0, dissipated_J = 0, supplied_J = 0;
    double stored_J() const { return kinetic_J + strain_J; }
  };

  class PlateModel
  {
  public:
    virtual ~PlateModel() = default;

    virtual std::string name() const = 0;

    // Largest step for which the time integration is stable (infinity if unconditionally
    // stable). The driver refuses a user step above it.
    virtual double stable_time_step() const = 0;
    // Fixes the step and the time of the current level (before the first advance()).
    virtual void initialize(double time_step_s, double start_time_s) = 0;
    virtual double time() const = 0;

    virtual void surface(const std::vector<SurfacePoint> &points,
                         std::vector<SurfaceState>       &states) const = 0;
    virtual void advance(const std::vector<PointLoad> &loads) = 0;
    // Lowest and highest top-surface height now at the points of the box (bounds suffice);
    // {+inf, -inf} if the box misses the plate.
    virtual std::pair<double, double> surface_height_range(const SurfaceBox &box) const = 0;
    virtual void response(const std::vector<SurfacePoint> &points,
                          std::vector<ResponseSample>     &samples) const = 0;
    virtual PlateEnergies energies() const = 0;
    virtual void          reset_energy_accounts() = 0;

    // Extra mass-proportional damping (1/s) used while the scene settles; 0 removes it.
    virtual void set_settling_damping(double mass_damping_1_s) = 0;

    // False for a surface that no force moves (the rigid floor): the driver then applies
    // no excitation and computes no accelerance.
    virtual bool takes_loads() const { return true; }

    // Peak speed of a prescribed motion of the surface (a shaker floor); 0 if none.
    virtual double prescribed_speed_m_s() const { return 0; }

    // False if the state is no longer finite or bounded (a numerical blow-up).
    virtual bool state_is_sane() const = 0;

    // Backend facts for summary.json, written at its top level (grid, modes, ...): keys
    // that name the backend's own quantities, with their units.
    virtual void describe(JsonWriter &json) const = 0;
  };

  // Plate backends register here by name; each is built from its own subsection of
  // `Backend` and the scene's plate.
  using PlateRegistry = PluginRegistry<PlateModel, const PlateDescription &>;

  void declare_backend_parameters(const ParameterSection &backend_section);
  std::unique_ptr<PlateModel> create_plate(const ParameterSection &backend_section,
                                           const PlateDescription &plate);
} // namespace graindamp

// One line at the bottom of a backend's file:
//   GRAINDAMP_REGISTER_PLATE(FdtdPlate, "fdtd", "FDTD", "the paper's finite-difference plate")
#define GRAINDAMP_REGISTER_PLATE(Class, name, subsection, description)                   \
  namespace                                                                               \
  {                                                                                       \
    const bool Class##_registered = ::graindamp::PlateRegistry::instance().add(           \
      {name, subsection, description, &Class::declare_parameters,                         \
       [](const ::graindamp::ParameterSection &p, const ::graindamp::PlateDescription &d) \
         -> std::unique_ptr<::graindamp::PlateModel> { return std::make_unique<Class>(p, d); }}); \
  }
