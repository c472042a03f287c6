# The FEM plate backend: the deal.II Kirchhoff-Love plate (C0 interior penalty on FE_Q(p))
# or Reissner-Mindlin plate (MITC on FE_Q(p)^3), free edges, corner springs, stepped by
# Newmark's average-acceleration scheme with a CHOLMOD Cholesky factor of its effective matrix.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(graindamp_fem OBJECT
  fem_accuracy.cc
  fem_registration.cc
  fem_cell_checks.cc
  fem_mesh_choice.cc
  fem_plate.cc
  kirchhoff_love_c0ip.cc
  lagrange_cell_basis.cc
  newmark_integrator.cc
  plate_discretisation.cc
  reissner_mindlin_mitc.cc)
target_include_directories(graindamp_fem SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(graindamp_fem PUBLIC graindamp_plate graindamp_flags graindamp_eigen ${CHOLMOD_LIBRARY})
graindamp_use_deal_ii(graindamp_fem)
