#include "fem/plate_discretisation.h"

#include "fem/kirchhoff_love_c0ip.h"
#include "fem/reissner_mindlin_mitc.h"

#include <stdexcept>

namespace graindamp
{
  PlateTheory
  theory_from_name(const std::string &name)
  {
    if (name == "kirchhoff")
      return PlateTheory::kirchhoff;
    if (name == "mindlin")
      return PlateTheory::mindlin;
    throw std::invalid_argument("plate theory '" + name + "': expected kirchhoff or mindlin");
  }

  void
  PlateDiscretisation::finish_with_springs()
  {
    // k w(x_c) v(x_c) at the corner vertices, whose w dof is the displacement there.
    stiffness_ = bending_;
    for (const int dof : corner_dofs_)
      stiffness_.coeffRef(dof, dof) += plate_.corner_stiffness_N_m;
    mass_of_unit_motion_ = mass_ * heave_;
  }

  std::shared_ptr<const PlateDiscretisation>
  make_plate_discretisation(const PlateDescription &plate, const C0ipResolution &resolution)
  {
    if (resolution.theory == PlateTheory::mindlin)
      return std::make_shared<const ReissnerMindlinMitc>(plate, resolution);
    return std::make_shared<const KirchhoffLoveC0ip>(plate, resolution);
  }
} // namespace graindamp
