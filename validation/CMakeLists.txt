# Benchmarks and the cross-method validation (long runs; not part of the default ctest).
add_executable(bench_dem bench_dem.cc)
graindamp_link(bench_dem)
