# FDTD plate backend
add_library(graindamp_fdtd INTERFACE)
