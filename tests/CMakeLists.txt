# GoogleTest unit and integration tests, registered with ctest.
include(GoogleTest)

# The one test main: GoogleTest inside the process's MPI session.
add_library(graindamp_test_main OBJECT test_main.cc)
target_link_libraries(graindamp_test_main PUBLIC graindamp_flags GTest::gtest)

# Limits in s, scaled in the sanitizer build (GRAINDAMP_TEST_TIME_FACTOR).
math(EXPR discovery_timeout "60 * ${GRAINDAMP_TEST_TIME_FACTOR}")
math(EXPR test_timeout "900 * ${GRAINDAMP_TEST_TIME_FACTOR}")
# The order in which ctest -j starts tests without measured costs (a fresh build): the runs
# that take both cores first, then the slow ones, then the fast ones.
set(slow_test_cost 100)
set(two_core_test_cost 200)

# The tests' own plate backend (piston_plate.cc), registered in the test programs that link
# it and in a graindamp that offers it beside the program's backends, for the tests that run
# the command line on every backend.
add_executable(graindamp_with_test_plates ${PROJECT_SOURCE_DIR}/src/app/main.cc piston_plate.cc)
graindamp_link(graindamp_with_test_plates)

# graindamp_test(name [WITH_TEST_PLATES] [LONG_ONLY filter]): a test program of name.cc;
# WITH_TEST_PLATES links the tests' backends and runs the command line of
# graindamp_with_test_plates; the slow tests that LONG_ONLY's gtest filter matches are labelled
# `validation` (scripts/test --validation runs them; the default run does not).
function(graindamp_test name)
  cmake_parse_arguments(PARSE_ARGV 1 option "WITH_TEST_PLATES" "LONG_ONLY" "")
  set(program graindamp)
  add_executable(${name} ${name}.cc)
  if(option_WITH_TEST_PLATES)
    set(program graindamp_with_test_plates)
    target_sources(${name} PRIVATE piston_plate.cc)
  endif()
  graindamp_link(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest graindamp_test_main)
  target_compile_definitions(${name} PRIVATE GRAINDAMP_EXECUTABLE="$<TARGET_FILE:${program}>"
                             GRAINDAMP_TEST_TIME_FACTOR=${GRAINDAMP_TEST_TIME_FACTOR})
  add_dependencies(${name} ${program})
  # Labels: a test whose name starts with "Slow" is `slow` (a long run: a coupled scene, a
  # settled pack), every other one `fast`.  scripts/test -L fast  runs the fast ones only.
  # A slow test costs more (COST): ctest -j starts it first, so that no long test runs alone
  # at the end while the other cores idle (ctest's measured costs replace these after a run).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT ${discovery_timeout} TEST_FILTER "-*.Slow*:*/*.Slow*"
                       PROPERTIES TIMEOUT ${test_timeout} LABELS fast)
  if(option_LONG_ONLY)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT ${discovery_timeout}
                         TEST_FILTER "*.Slow*:*/*.Slow*-${option_LONG_ONLY}"
                         PROPERTIES TIMEOUT ${test_timeout} LABELS slow COST ${slow_test_cost})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT ${discovery_timeout}
                         TEST_FILTER "${option_LONG_ONLY}"
                         PROPERTIES TIMEOUT ${test_timeout} LABELS validation)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT ${discovery_timeout}
                         TEST_FILTER "*.Slow*:*/*.Slow*"
                         PROPERTIES TIMEOUT ${test_timeout} LABELS slow COST ${slow_test_cost})
  endif()
endfunction()

graindamp_test(test_hertz)
graindamp_test(test_restitution)
graindamp_test(test_friction)
graindamp_test(test_rolling_resistance)
graindamp_test(test_snapshot_arrangement)
graindamp_test(test_species)
graindamp_test(test_energy)
graindamp_test(test_neighbour_list)
graindamp_test(test_threads)
graindamp_test(test_bad_input)
graindamp_test(test_check_command)
graindamp_test(test_fuzz_readers)
graindamp_test(test_reader_refusals)
graindamp_test(test_parameters)
graindamp_test(test_run_outputs)
graindamp_test(test_fdtd_modes)
graindamp_test(test_fdtd_stability)
graindamp_test(test_fdtd_scheme)
graindamp_test(test_fdtd_coupling)
graindamp_test(test_fdtd_interpolation)
# fem_mindlin's slow contract checks (coupled runs, two minutes of the default run's CPU) run
# with the validation label: its fast ones, and the theory's own tests, run by default.
graindamp_test(test_plate_contract WITH_TEST_PLATES LONG_ONLY "*/PlateContract.Slow*/fem_mindlin")
graindamp_test(test_subcycling WITH_TEST_PLATES)
graindamp_test(test_coupling_order)
graindamp_test(test_state)
graindamp_test(test_located_points)
graindamp_test(test_contact_laws)
graindamp_test(test_static_pack)
graindamp_test(test_slepc_eigensolver)
graindamp_test(test_compare)
graindamp_test(test_validate)
graindamp_test(test_ensemble)
graindamp_test(test_ensemble_average)
graindamp_test(test_determinism)
graindamp_test(test_records)
graindamp_test(test_run_peaks)
graindamp_test(test_bare_plate_response)
graindamp_test(test_restart)
graindamp_test(test_accuracy)
graindamp_test(test_backend_choice)
graindamp_test(test_auto_plate_model)
graindamp_test(test_under_loads)
graindamp_test(test_run_warnings)
target_link_libraries(test_accuracy PRIVATE graindamp_ritz)

# Ensembles and sweeps under `mpirun -np 2`: two processors while it runs.
find_program(GRAINDAMP_MPIEXEC NAMES mpirun mpiexec REQUIRED
             DOC "Open MPI's mpirun (Debian's openmpi-bin), for the two-rank tests")
add_executable(test_mpi_runs test_mpi_runs.cc)
graindamp_link(test_mpi_runs)
target_link_libraries(test_mpi_runs PRIVATE GTest::gtest graindamp_test_main)
target_compile_definitions(test_mpi_runs PRIVATE GRAINDAMP_EXECUTABLE="$<TARGET_FILE:graindamp>"
                           GRAINDAMP_MPIEXEC="${GRAINDAMP_MPIEXEC}")
add_dependencies(test_mpi_runs graindamp)
gtest_discover_tests(test_mpi_runs DISCOVERY_TIMEOUT ${discovery_timeout}
                     PROPERTIES TIMEOUT ${test_timeout} LABELS slow PROCESSORS 2
                                COST ${two_core_test_cost})

# Output/VTK interval on every backend, read back with VTK's readers (python3-vtk9 in the
# Python that has matplotlib).
add_test(NAME VtkOutput.ReadBack
         COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_vtk_output.py
                 $<TARGET_FILE:graindamp> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/vtk_output)
set_tests_properties(VtkOutput.ReadBack PROPERTIES TIMEOUT ${test_timeout} LABELS fast)

# The validation suite itself: its mode cases against published and Ritz references in the
# default run (about 20 s), and --quick (about 4 minutes on 2 cores) with the extremes matrix
# at small sizes (about 4 minutes) as label `validation`, which scripts/test runs only with
# --validation (graindamp validate and validate --extremes run them alone): every tolerance
# of validation/cases/ must hold, and every cell of the matrix run or be refused with a reason.
add_test(NAME ValidateModes
         COMMAND graindamp validate --quick --jobs 2 --output ${CMAKE_BINARY_DIR}/validation-modes
                 --only free_square_leissa nafems_fv12 paper_plate_free_ritz paper_springs_ritz
                        stiff_springs_corner_limit)
set_tests_properties(ValidateModes PROPERTIES TIMEOUT 900 LABELS slow PROCESSORS 2
                                              COST ${two_core_test_cost})
add_test(NAME ValidateQuick
         COMMAND graindamp validate --quick --jobs 2 --output ${CMAKE_BINARY_DIR}/validation-quick)
set_tests_properties(ValidateQuick PROPERTIES TIMEOUT 900 LABELS "slow;validation" PROCESSORS 2
                                              COST ${two_core_test_cost})
# The explicit backends' cells of the extremes matrix in the default run (about 30 s), the
# whole small matrix as label `validation`.
add_test(NAME ExtremesSmall.FdtdAndRigid
         COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_SOURCE_DIR}/validation/extremes/extremes.py
                 --graindamp $<TARGET_FILE:graindamp> --size small --jobs 2 --backends fdtd rigid
                 --output ${CMAKE_BINARY_DIR}/extremes-small-fdtd-rigid)
add_test(NAME ExtremesSmall
         COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_SOURCE_DIR}/validation/extremes/extremes.py
                 --graindamp $<TARGET_FILE:graindamp> --size small --jobs 2
                 --output ${CMAKE_BINARY_DIR}/extremes-small)
set_tests_properties(ExtremesSmall.FdtdAndRigid PROPERTIES TIMEOUT 1200 LABELS slow
                                                           PROCESSORS 2 COST ${two_core_test_cost})
set_tests_properties(ExtremesSmall PROPERTIES TIMEOUT 1200 LABELS "slow;validation" PROCESSORS 2
                                             COST ${two_core_test_cost})
# It counts PETSc objects through PETSc's logging hooks: PETSc's headers, from deal.II's.
graindamp_use_deal_ii(test_slepc_eigensolver)

# Threads: the paper's scene, and a bed of 2000 spheres on a finer grid, on every backend
# with 1, 2 and 3 threads, to the same bits (the bed's `modal` reading its contact points
# through the basis's nodal fields, the paper scene's through its cached rows).
add_test(NAME Threads.ThePaperSceneHasTheBitsOfOneThreadOnTwoAndThree
         COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_SOURCE_DIR}/validation/bit_identity.py
                 --graindamp $<TARGET_FILE:graindamp> --threads 1 2 3
                 --set "Simulation/Settling time=0.02" --set "Simulation/End time=0.02")
add_test(NAME Threads.ABedOf2000SpheresHasTheBitsOfOneThreadOnTwoAndThree
         COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_SOURCE_DIR}/validation/bit_identity.py
                 --graindamp $<TARGET_FILE:graindamp> --threads 1 2 3
                 --set Particles/Count=2000 --set "Container/Size x=0.2"
                 --set "Container/Size y=0.2" --set "Particles/Lattice spacing=0.008"
                 --set "Backend/FDTD/Grid spacing=0.0035" --set "Backend/Rigid/Motion amplitude=0.0005"
                 --set "Backend/Modal/Shape evaluation=nodal fields"
                 --set "Simulation/Settling time=0.003" --set "Simulation/End time=0.001"
                 --set "Output/Particle interval=0.0005")
# GRAINDAMP_TEST_PARALLEL_FROM=0: every loop in parallel, however short (src/base/threads.h).
set_tests_properties(Threads.ThePaperSceneHasTheBitsOfOneThreadOnTwoAndThree
                     Threads.ABedOf2000SpheresHasTheBitsOfOneThreadOnTwoAndThree
                     PROPERTIES TIMEOUT ${test_timeout} LABELS slow PROCESSORS 2
                                COST ${two_core_test_cost}
                                ENVIRONMENT GRAINDAMP_TEST_PARALLEL_FROM=0)

# The layers: no include runs upwards (the layers and backends as the top-level
# CMakeLists.txt lists them), and the check finds the upward includes of a tree of its own.
add_test(NAME Layers.NoIncludeRunsUpwards
         COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${CMAKE_SOURCE_DIR}
                 --layers ${GRAINDAMP_LAYERS} --backends ${GRAINDAMP_BACKENDS})
add_test(NAME Layers.TheCheckFindsAnUpwardInclude
         COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)
set_tests_properties(Layers.NoIncludeRunsUpwards Layers.TheCheckFindsAnUpwardInclude
                     PROPERTIES LABELS fast)
# The house rules: no production file over 700 lines, no function over 80, no class with more
# than 25 data members; and the check finds the breaches of a tree of its own.
add_test(NAME House.RulesHold
         COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_house.py ${CMAKE_SOURCE_DIR}
                 --backends ${GRAINDAMP_BACKENDS})
add_test(NAME House.TheCheckFindsABreach
         COMMAND ${GRAINDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_house.py --self-test)
set_tests_properties(House.RulesHold House.TheCheckFindsABreach PROPERTIES LABELS fast)

# The style: every C++ file of the tree as .clang-format (deal.II 9.4's style, 100 columns)
# formats it, checked with Debian's clang-format-14.
find_program(GRAINDAMP_CLANG_FORMAT clang-format-14)
if(GRAINDAMP_CLANG_FORMAT)
  add_test(NAME Style.ClangFormat
           COMMAND sh -c "git ls-files '*.h' '*.cc' | xargs ${GRAINDAMP_CLANG_FORMAT} --dry-run -Werror"
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Style.ClangFormat PROPERTIES LABELS fast)
endif()

# The Rayleigh-Ritz reference (validation/ritz) on its own: it links none of the project's
# core, since it is the independent method the plate backends are checked against.
add_executable(test_ritz_reference test_ritz_reference.cc)
target_link_libraries(test_ritz_reference PRIVATE graindamp_ritz graindamp_flags GTest::gtest
                      GTest::gtest_main)
gtest_discover_tests(test_ritz_reference DISCOVERY_TIMEOUT ${discovery_timeout}
                     PROPERTIES TIMEOUT ${test_timeout} LABELS fast)
graindamp_test(test_fem_plate)
graindamp_test(test_reissner_mindlin)
target_link_libraries(test_fem_plate PRIVATE graindamp_ritz)
graindamp_test(test_modal_step)
graindamp_test(test_modal_plate)
graindamp_test(test_modal_shape_cache)
graindamp_test(test_mixed_precision_shapes)
graindamp_test(test_nodal_field_shapes)
target_link_libraries(test_modal_plate PRIVATE graindamp_ritz)
