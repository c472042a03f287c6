# The FDTD plate backend: the paper's finite-difference Kirchhoff plate.
add_library(graindamp_fdtd OBJECT
  fdtd_modes.cc
  fdtd_plate.cc
  kirchhoff_grid_operator.cc)
target_link_libraries(graindamp_fdtd PUBLIC graindamp_flags graindamp_eigen)
# GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's AVX-512 kernels
# (gemm_pack_rhs) that the Eigen products of this backend instantiate.
target_compile_options(graindamp_fdtd PRIVATE -Wno-maybe-uninitialized)
