// A `modal` basis small enough for tests of its parts: a coarse fem source (4 x 4 cells) and
// its 20 lowest modes, without the static correction or the cache folder.
#pragma once

#include "fem/fem_plate.h"
#include "modal/modal_basis.h"

#include <memory>

namespace graindamp::testing
{
  struct CoarseModalBasis
  {
    PlateDescription plate;
    ModalBasis       basis;

    CoarseModalBasis()
      : basis(std::make_unique<FemPlate>(plate, resolution()), plate, {}, options())
    {}
    static C0ipResolution
    resolution()
    {
      C0ipResolution r;
      r.cells_x = r.cells_y = 4;
      return r;
    }
    static ModalOptions
    options()
    {
      ModalOptions o;
      o.modes             = 20;
      o.static_correction = false;
      return o;
    }
  };
} // namespace graindamp::testing
