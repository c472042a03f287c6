# The core of graindamp, one object library assembled from the parts below, each folder
# a part of the program (see its CMakeLists.txt for what it holds). A backend lives in its
# own top-level folder (fdtd/, fem/, modal/) and registers itself by name.
add_library(graindamp_core OBJECT)
add_subdirectory(base)
add_subdirectory(dem)
add_subdirectory(plate)
add_subdirectory(coupling)
add_subdirectory(io)
add_subdirectory(app)
target_link_libraries(graindamp_core PUBLIC graindamp_flags graindamp_eigen FFTW3::fftw3)
graindamp_use_deal_ii(graindamp_core)
