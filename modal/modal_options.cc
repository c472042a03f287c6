#include "modal/modal_options.h"

#include "modal/modal_accuracy.h"

#include "src/base/errors.h"
#include "src/base/parameters.h"
#include "src/base/text.h"
#include "src/plate/accuracy_models.h"

#include <cmath>
#include <cstdlib>

namespace graindamp
{
  namespace
  {
    // More modes than this are refused (refuse_more_modes_than_computable).
    constexpr double most_modes = 2500;
  } // namespace

  // Weyl's law for a plate, N(omega) = A omega / (4 pi) sqrt(rho h / D), counts the modes
  // below the cut-off (a free plate has somewhat more low modes than it counts). The
  // eigen-solve's time grows about like N^2: above most_modes it would take hours, and the
  // user should hear so before it starts. A count asked for is taken as it is.
  void
  refuse_more_modes_than_computable(const PlateDescription &plate,
                                    const ModeRequest      &request,
                                    const double            cutoff_factor)
  {
    const double area  = plate.length_x_m * plate.length_y_m;
    const double omega = 2 * M_PI * request.cutoff_Hz;
    const double estimate =
      request.count > 0 ? request.count :
                          area * omega / (4 * M_PI) *
                            std::sqrt(plate.mass_per_area_kg_m2() / plate.flexural_rigidity_N_m());
    if (estimate > most_modes)
      throw InputError(request.count > 0 ? "Backend/Modal/Modes" : "Simulation/Frequency band",
                       request.count > 0 ? std::to_string(request.count) :
                                           format_display(request.cutoff_Hz / cutoff_factor),
                       "a band whose modes `modal` can compute: this plate has about " +
                         format_display(std::round(estimate)) + " modes below " +
                         format_display(request.cutoff_Hz) + " Hz (Backend/Modal/Cutoff factor x " +
                         "the band), more than " + format_display(most_modes) +
                         ", whose eigen-solve would take hours; lower the band, or use "
                         "Backend/Type = fem or fdtd");
  }


  bool
  uses_nodal_fields(const ModalOptions &options, const long source_nodes)
  {
    if (options.shape_evaluation == "auto")
      return options.predicted_points >= static_cast<double>(source_nodes);
    return options.shape_evaluation == "nodal fields";
  }

  ModalOptions
  modal_options_for(const ParameterSection &own,
                    const PlateDescription &plate,
                    const ModellingNeeds   &needs)
  {
    ModalOptions o;
    o.modes                        = static_cast<int>(own.get_integer("Modes"));
    o.cutoff_factor                = own.get_double("Cutoff factor");
    o.static_correction            = own.get_bool("Static correction");
    o.double_shapes                = own.get("Shape precision") == "double";
    o.shape_evaluation             = own.get("Shape evaluation");
    o.predicted_points             = needs.predicted_contact_points;
    o.static_points_per_wavelength = own.get_double("Static points per wavelength");
    const std::string cache        = own.get("Cache");
    o.cache_folder                 = cache == "none"    ? "" :
                                     cache == "default" ? default_modal_cache_folder() :
                                                          cache;
    o.time_step_s                  = own.get_double("Time step");
    // Simulation/Accuracy: the source's mesh takes accuracy::space_share of the target
    // (built by the source's own backend from the same needs), the truncation the rest: the
    // cut-off factor from accuracy::modal_cutoff_factor, with the static correction on
    // (without it no cut-off meets a target below 1.8 %), unless the scene set them.
    if (needs.accuracy > 0 && o.modes == 0 && !own.was_set("Cutoff factor"))
      {
        o.accuracy_target = needs.accuracy;
        o.cutoff_factor =
          accuracy::modal_cutoff_factor((1 - accuracy::space_share) * needs.accuracy);
        if (!own.was_set("Static correction"))
          o.static_correction = true;
      }
    // Under the loads: a cut-off of at least modal_reach_cutoff of the loads' reach, unless
    // the scene set the cut-off or the mode count.
    const double reach_factor =
      accuracy::modal_reach_cutoff * needs.load_reach_Hz / needs.frequency_band_Hz;
    if (o.modes == 0 && !own.was_set("Cutoff factor") && reach_factor > o.cutoff_factor)
      {
        o.cutoff_factor = reach_factor;
        o.load_reach_Hz = needs.load_reach_Hz;
      }
    // And of the particles' contacts, where the plate has few enough modes below it.
    const double contact_cutoff_Hz = accuracy::modal_contact_cutoff * needs.contact_reach_Hz;
    if (o.modes == 0 && !own.was_set("Cutoff factor") &&
        contact_cutoff_Hz > o.cutoff_factor * needs.frequency_band_Hz)
      {
        if (modes_below(plate, contact_cutoff_Hz) <= accuracy::modal_most_modes_for_contacts)
          {
            o.cutoff_factor    = contact_cutoff_Hz / needs.frequency_band_Hz;
            o.contact_reach_Hz = needs.contact_reach_Hz;
            o.load_reach_Hz    = 0; // the contacts' reach sets the cut-off
          }
        else
          o.contact_reach_left_Hz = needs.contact_reach_Hz;
      }
    return o;
  }

  double
  modal_truncation_error(const ModalOptions &o)
  {
    return o.static_correction ? accuracy::modal_truncation_error(o.cutoff_factor) :
                                 accuracy::modal_uncorrected_error;
  }

  void
  declare_modal_parameters(const ParameterSection &own)
  {
    own.declare("Modes",
                "0",
                ValueSpec::integer(0, 100000),
                "Eigenmodes kept. 0 = automatic: every mode below Cutoff factor x "
                "Simulation/Frequency band.");
    own.declare("Cutoff factor",
                "4",
                ValueSpec::real(1, 100, ""),
                "With Modes = 0, the modes below this multiple of Simulation/Frequency band "
                "are kept (the rigid and near-rigid ones included); unset, with particles, "
                "at least 1.2 of the hammer's reach 1 / T and 1.25 of the contacts' 1 / t_c "
                "(modal/modal_accuracy.h, under the loads). The contacts excite the "
                "modes above the band, which the static correction holds without their "
                "inertia: on the paper's scene at 200 N the RMS acceleration of the first 50 ms "
                "was 12.9 m/s^2 at a cut-off of 3, 15.9 at 4, 15.6 at 5 and 14.8 at 6 (fdtd "
                "14.9 +- 0.7, fem 14.7), at 100 N the particles' dissipation 1.3 % high at 3; "
                "the bare plate was already within 0.07 dB of fem at 2. 4 costs 5 % more "
                "plate time than 3 (validation/bench_modal.py).");
    own.declare("Source",
                "fem",
                ValueSpec::selection({"fem", "fdtd"}),
                "The discretisation the modes are computed from, with its own Backend "
                "subsection (FEM or FDTD) and the scene's band.");
    own.declare("Static correction",
                "true",
                ValueSpec::boolean(),
                "Add the truncated modes' static compliance under the loads: residual static "
                "responses to unit loads on a grid over the region the particles reach and at "
                "the hammer (modal truncation augmentation), stepped with the modes.");
    own.declare("Static points per wavelength",
                "10",
                ValueSpec::real(0.5, 64, ""),
                "The static correction's load points: a grid over the region the particles "
                "reach, this many per bending wavelength at the highest kept mode. At the "
                "points the plate's compliance is the full discretisation's; between them "
                "at least 98 % of the part the modes leave out (93 % at 6, 66 % at 4; "
                "tests/test_modal_plate.cc).");
    own.declare("Shape precision",
                "mixed",
                ValueSpec::selection({"mixed", "double"}),
                "How the mode shapes at the contacts are held and summed: mixed = the 8 "
                "lowest basis vectors (rigid, near-rigid and first elastic modes, which carry "
                "the large amplitudes) in double, the rest in float, which errs by about 1e-7 "
                "of their part of the surface and the loads and takes 0.7 of the time "
                "(modal/mixed_precision_shapes.h); double = all in double, for checks at "
                "double round-off.");
    own.declare("Shape evaluation",
                "auto",
                ValueSpec::selection({"auto", "cached rows", "nodal fields"}),
                "How the mode shapes at the contacts are evaluated: cached rows = each contact "
                "point's shapes combined from the basis once and kept (3 x the basis's size "
                "values a point, read each plate step: the cheaper for up to some hundreds of "
                "points); nodal fields = the basis's displacement and velocity at the source's "
                "nodes once a plate step, read at each point from its cell's nodes, and the "
                "loads summed on the nodes (the cheaper for a bed that covers much of the "
                "plate); auto = nodal fields where the contact points predicted on the plate "
                "are at least the source's nodes. Both are exact to round-off "
                "(modal/entry_shapes.h); nodal fields are in double whatever the Shape "
                "precision.");
    own.declare("Cache",
                "default",
                ValueSpec::text("a folder, 'default' or 'none'"),
                "Folder where computed mode sets are kept and looked up (one file per plate, "
                "springs and discretisation). default = $XDG_CACHE_HOME/graindamp/modes, else "
                "$HOME/.cache/graindamp/modes; none = compute every time.");
    own.declare("Time step",
                "0",
                ValueSpec::non_negative("s", 1),
                "The plate's step. 0 = automatic: without particles the step whose load hold "
                "errs by (omega dt)^2/24 = 1e-4 at the band; with them also the contacts' "
                "resolution and the coupling's stability (src/coupling/time_step.h).");
  }

  std::string
  default_modal_cache_folder()
  {
    if (const char *xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
      return std::string(xdg) + "/graindamp/modes";
    if (const char *home = std::getenv("HOME"); home && *home)
      return std::string(home) + "/.cache/graindamp/modes";
    return "";
  }
} // namespace graindamp
