# graindamp: granular damping of plate bending vibration (DEM coupled to plate models).
#
# Dependencies come from Debian 12 packages only (installed by scripts/setup): deal.II 9.4
# with PETSc (and its MUMPS), SLEPc and Open MPI; SuiteSparse's CHOLMOD (which deal.II's
# package brings); Eigen3, FFTW3, GoogleTest; matplotlib and VTK's Python modules for the
# plots and pictures.
cmake_minimum_required(VERSION 3.18)
project(graindamp VERSION 0.1 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

option(GRAINDAMP_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
option(GRAINDAMP_FUZZ "Build the readers' libFuzzer targets, everything instrumented (clang; tests/fuzz)" OFF)
option(GRAINDAMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (preset sanitize, build-sanitize/)" OFF)
# The sanitizers of the sanitizer build (GRAINDAMP_SANITIZE) and of the fuzz targets.
set(GRAINDAMP_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
# How many times longer the tests may take than their limits say (ctest's TIMEOUT, the
# discovery of GoogleTest cases, the fuzz test's bound per input): 4 in the sanitizer build.
# Derived from GRAINDAMP_SANITIZE at every configure, so that turning it on or off changes it.
# (The instrumented build is slower, most of all in the start and exit of the many short
# processes the tests run; doc/developing.md describes the sanitizer build.)
if(GRAINDAMP_SANITIZE)
  set(GRAINDAMP_TEST_TIME_FACTOR 4)
else()
  set(GRAINDAMP_TEST_TIME_FACTOR 1)
endif()

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
include(${DEAL_II_TARGET_CONFIG}) # the imported targets deal.ii / deal.ii.g
if(NOT DEAL_II_WITH_PETSC OR NOT DEAL_II_WITH_SLEPC)
  message(FATAL_ERROR "graindamp needs deal.II built with PETSc and SLEPc (Debian's libdeal.ii-dev is).")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(FFTW3 REQUIRED)
find_package(GTest REQUIRED)
include(FindMatplotlibPython)
find_matplotlib_python(GRAINDAMP_PYTHON)

# Flags for graindamp's own code. deal.II's flags are only applied to the few
# files that include deal.II (see graindamp_use_deal_ii below).
set(GRAINDAMP_OPT_FLAGS -O3 -fno-math-errno)
if(GRAINDAMP_NATIVE)
  list(APPEND GRAINDAMP_OPT_FLAGS -march=native)
endif()
add_library(graindamp_flags INTERFACE)
# GCC 12 reports false -Wmaybe-uninitialized warnings inside Eigen's AVX-512 kernels.
target_compile_options(graindamp_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized> $<$<CONFIG:Release>:${GRAINDAMP_OPT_FLAGS}>)
# gold links against deal.II's long list of libraries much faster than ld.bfd does (deal.II's
# own configuration uses gold too).
target_link_options(graindamp_flags INTERFACE -fuse-ld=gold)
# Eigen would run its products on OpenMP's threads (graindamp is built with OpenMP) and
# split them by the number of threads: the threads are graindamp's own (src/base/threads.h).
target_compile_definitions(graindamp_flags INTERFACE
  EIGEN_DONT_PARALLELIZE
  GRAINDAMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GRAINDAMP_PYTHON="${GRAINDAMP_PYTHON}")
target_include_directories(graindamp_flags INTERFACE ${CMAKE_SOURCE_DIR})
if(GRAINDAMP_SANITIZE)
  # GCC's sanitizers, on graindamp's code (deal.II, PETSc and Open MPI are Debian's, not
  # instrumented). Every executable gets the sanitizers' options compiled in
  # (tests/sanitizers/default_options.cc): exit status 99 on a finding, the LSan suppressions.
  target_compile_options(graindamp_flags INTERFACE ${GRAINDAMP_SANITIZERS})
  target_link_options(graindamp_flags INTERFACE ${GRAINDAMP_SANITIZERS})
  target_sources(graindamp_flags INTERFACE
    $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:${CMAKE_SOURCE_DIR}/tests/sanitizers/default_options.cc>)
endif()
# The build's name, for the checkpoints (cmake/write_build_version.cmake): generated/
# build_version.h, brought up to date at every build.
add_custom_target(graindamp_build_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/build_version.h -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}"
          "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
          -P ${CMAKE_SOURCE_DIR}/cmake/write_build_version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_version.h)
# Eigen as a system library: its code is not ours to warn about.
get_target_property(EIGEN3_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_library(graindamp_eigen INTERFACE)
target_include_directories(graindamp_eigen SYSTEM INTERFACE ${EIGEN3_INCLUDES})

# Link a target against the release build of deal.II (headers, definitions, library).
function(graindamp_use_deal_ii target)
  target_include_directories(${target} SYSTEM PRIVATE ${DEAL_II_INCLUDE_DIRS})
  target_compile_definitions(${target} PRIVATE ${DEAL_II_USER_DEFINITIONS} ${DEAL_II_USER_DEFINITIONS_RELEASE})
  target_link_libraries(${target} PUBLIC ${DEAL_II_TARGET_RELEASE})
endfunction()

# The layers of the core, lowest first: each is src/LAYER/, an object library
# graindamp_LAYER that links only the layers below it. The plate backends, each a top-level
# folder and an object library graindamp_BACKEND, sit beside plate: they use base and plate
# only, and only app may use them. No include runs upwards (the test
# Layers.NoIncludeRunsUpwards, tests/check_layers.py, reads these lists).
set(GRAINDAMP_LAYERS base plate dem io coupling app)
set(GRAINDAMP_BACKENDS fdtd fem modal)
add_subdirectory(src)
foreach(backend ${GRAINDAMP_BACKENDS})
  add_subdirectory(${backend})
endforeach()

# Every executable links every object library directly (objects are not passed on
# transitively), so every backend and contact law registers itself.
set(GRAINDAMP_LIBRARIES "")
foreach(part ${GRAINDAMP_LAYERS} ${GRAINDAMP_BACKENDS})
  list(APPEND GRAINDAMP_LIBRARIES graindamp_${part})
endforeach()
function(graindamp_link target)
  target_link_libraries(${target} PRIVATE ${GRAINDAMP_LIBRARIES} graindamp_flags)
endfunction()

add_executable(graindamp src/app/main.cc)
graindamp_link(graindamp)

enable_testing()
add_subdirectory(tests)
if(GRAINDAMP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(validation)

# `graindamp validate` runs the Rayleigh-Ritz reference (validation/ritz).
set_property(SOURCE src/app/validate_command.cc TARGET_DIRECTORY graindamp_app APPEND PROPERTY
  COMPILE_DEFINITIONS GRAINDAMP_RITZ_EXECUTABLE="$<TARGET_FILE:ritz_modes>")
add_dependencies(graindamp ritz_modes ritz_accelerance)
