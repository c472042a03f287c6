# The Rayleigh-Ritz reference for free rectangular plates on corner springs: Eigen only,
# no code shared with the backends (src/, fdtd/, fem/), so that it can check them.
add_library(graindamp_ritz STATIC ritz_plate.cc)
target_link_libraries(graindamp_ritz PUBLIC graindamp_flags graindamp_eigen)

# The convergence table of a plate's frequencies in the number of Legendre terms:
#   build/validation/ritz/ritz_modes --help
add_executable(ritz_modes ritz_modes.cc)
target_link_libraries(ritz_modes PRIVATE graindamp_ritz graindamp_flags)

# The forced response with a resting particle (a point oscillator), for `graindamp validate`:
#   build/validation/ritz/ritz_accelerance --oscillator X,Y,MASS,STIFFNESS ... > ritz.csv
target_sources(graindamp_ritz PRIVATE ritz_response.cc)
add_executable(ritz_accelerance ritz_accelerance.cc)
target_link_libraries(ritz_accelerance PRIVATE graindamp_ritz graindamp_flags)
