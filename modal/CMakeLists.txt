# The SLEPc eigen-solver and the modal-reduced plate backend: the lowest eigenpairs of
# K x = lambda M x by shift-and-invert Krylov-Schur, generic over the discretisation.
add_library(graindamp_modal OBJECT
  cached_row_shapes.cc
  exact_modal_step.cc
  modal_basis.cc
  modal_options.cc
  mixed_precision_shapes.cc
  modal_accuracy.cc
  modal_registration.cc
  modal_oscillators.cc
  modal_plate.cc
  mode_cache.cc
  nodal_field_shapes.cc
  plate_modes.cc
  shape_cache.cc
  slepc_eigensolver.cc
  truncation_augmentation.cc)
target_link_libraries(graindamp_modal PUBLIC graindamp_plate graindamp_flags graindamp_eigen ${CHOLMOD_LIBRARY})
target_include_directories(graindamp_modal SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR})
# PETSc's and SLEPc's headers and libraries come with deal.II's.
graindamp_use_deal_ii(graindamp_modal)
