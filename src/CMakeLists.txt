# The core of graindamp by layer, lowest first (GRAINDAMP_LAYERS, the top-level
# CMakeLists.txt): each folder an object library that links the layer below it (and so all
# below), each folder's CMakeLists.txt says what it holds. A backend lives in its own
# top-level folder (fdtd/, fem/, modal/) and registers itself by name.
set(below "")
foreach(layer ${GRAINDAMP_LAYERS})
  add_library(graindamp_${layer} OBJECT)
  target_link_libraries(graindamp_${layer} PUBLIC graindamp_flags graindamp_eigen FFTW3::fftw3 ${below})
  graindamp_use_deal_ii(graindamp_${layer})
  add_subdirectory(${layer})
  set(below graindamp_${layer})
endforeach()
