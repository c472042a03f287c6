# Benchmarks and the cross-method validation (long runs; not part of the default ctest).
add_executable(bench_dem bench_dem.cc)
graindamp_link(bench_dem)

add_executable(plate_modes plate_modes.cc)
graindamp_link(plate_modes)

add_executable(bench_fdtd bench_fdtd.cc)
graindamp_link(bench_fdtd)
