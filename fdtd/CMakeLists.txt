# The FDTD plate backend: the paper's finite-difference Kirchhoff plate.
add_library(graindamp_fdtd OBJECT
  fdtd_accuracy.cc
  fdtd_grid_sizing.cc
  fdtd_registration.cc
  fdtd_modes.cc
  fdtd_plate.cc
  fdtd_scheme.cc
  fdtd_surface_reader.cc
  kirchhoff_grid_operator.cc)
target_link_libraries(graindamp_fdtd PUBLIC graindamp_plate graindamp_flags graindamp_eigen)
