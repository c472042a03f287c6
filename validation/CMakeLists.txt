# Benchmarks and the cross-method validation (long runs; not part of the default ctest).
add_executable(bench_dem bench_dem.cc)
graindamp_link(bench_dem)

add_executable(bench_fdtd bench_fdtd.cc)
graindamp_link(bench_fdtd)

# The semi-implicit stiffness damping's cost and gain on the fdtd plate (README).
add_executable(bench_fdtd_xi bench_fdtd_xi.cc)
graindamp_link(bench_fdtd_xi)

# The paper's claims on its scene (about 2 minutes on two cores):
#   cmake --build build --target paper-claims     (writes results/paper_claims/)
add_custom_target(paper-claims
  COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paper_claims.py
          --graindamp $<TARGET_FILE:graindamp> --output ${CMAKE_SOURCE_DIR}/results/paper_claims
  DEPENDS graindamp
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  USES_TERMINAL)
add_subdirectory(ritz)

# One scene on two threads against one: validation/bench_threads.cc.
add_executable(bench_threads bench_threads.cc)
graindamp_link(bench_threads)
# The settled static bed it keeps, in its own build folder.
target_compile_definitions(bench_threads PRIVATE GRAINDAMP_BENCH_FOLDER="${CMAKE_CURRENT_BINARY_DIR}")

# Whether a threaded sparse Cholesky would speed up the fem plate's step: its solve timed
# with CHOLMOD's simplicial and supernodal factors (validation/bench_fem_solve.cc).
add_executable(bench_fem_solve bench_fem_solve.cc)
graindamp_link(bench_fem_solve)
