# libFuzzer targets of the readers (-DGRAINDAMP_FUZZ=ON, with a compiler that has
# -fsanitize=fuzzer: clang; on Debian clang-14 with libclang-rt-14-dev and libomp-14-dev).
# Everything of graindamp in this build is instrumented for the fuzzer's coverage and built
# with AddressSanitizer and UndefinedBehaviorSanitizer, so use a build folder of its own:
#
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DGRAINDAMP_FUZZ=ON
#   make -C build-fuzz -j2 fuzz_csv_readers fuzz_scene_reader
#
# fuzz_csv_readers links only the readers' sources; fuzz_scene_reader links the core and the
# backends whose declared parameters (Backend/FDTD, ...) a scene may set.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *, std::size_t) { return 0; }
]] GRAINDAMP_HAS_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT GRAINDAMP_HAS_LIBFUZZER)
  message(WARNING "GRAINDAMP_FUZZ: ${CMAKE_CXX_COMPILER} cannot build with -fsanitize=fuzzer; "
                  "the fuzz targets are not built (use clang++-14 with libclang-rt-14-dev)")
  return()
endif()

target_compile_options(graindamp_flags INTERFACE -fsanitize=fuzzer-no-link ${GRAINDAMP_SANITIZERS})
target_link_options(graindamp_flags INTERFACE ${GRAINDAMP_SANITIZERS})
# gold warns of every AddressSanitizer check symbol; clang takes the last -fuse-ld.
find_program(GRAINDAMP_LLD ld.lld)
if(GRAINDAMP_LLD)
  target_link_options(graindamp_flags INTERFACE -fuse-ld=lld)
endif()

add_executable(fuzz_csv_readers fuzz_csv_readers.cc
  ${CMAKE_SOURCE_DIR}/src/base/parameters.cc
  ${CMAKE_SOURCE_DIR}/src/base/text.cc
  ${CMAKE_SOURCE_DIR}/src/coupling/excitation.cc
  ${CMAKE_SOURCE_DIR}/src/dem/particle_arrangement.cc
  ${CMAKE_SOURCE_DIR}/src/base/csv_table.cc
  ${CMAKE_SOURCE_DIR}/src/io/frequency_response_file.cc
  ${CMAKE_SOURCE_DIR}/src/plate/plate_description.cc)
target_link_libraries(fuzz_csv_readers PRIVATE graindamp_flags graindamp_eigen)
target_link_options(fuzz_csv_readers PRIVATE -fsanitize=fuzzer)

# The core without its command line and every backend: a scene may set Backend/Type and
# the subsections of every backend.
add_executable(fuzz_scene_reader fuzz_scene_reader.cc)
list(REMOVE_ITEM GRAINDAMP_LIBRARIES graindamp_app)
target_link_libraries(fuzz_scene_reader PRIVATE ${GRAINDAMP_LIBRARIES} graindamp_flags)
target_link_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer)

# The seeds: the first byte chooses the format or the reader (see each target's header).
file(READ ${CMAKE_SOURCE_DIR}/validation/scenes/paper.prm paper_prm)
file(READ ${CMAKE_SOURCE_DIR}/validation/scenes/paper.json paper_json)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds-scene/paper.prm "p${paper_prm}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds-scene/paper.json "k${paper_json}")
# The same scene on each backend (GRAINDAMP_BACKENDS and the rigid floor), and on modal with a
# parameter of its own subsection set.
foreach(backend ${GRAINDAMP_BACKENDS} rigid)
  string(REPLACE "set Type = fdtd" "set Type = ${backend}" scene "${paper_prm}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds-scene/paper-${backend}.prm "p${scene}")
endforeach()
string(REPLACE "set Type = fdtd" "set Type = modal\n  subsection Modal\n    set Cutoff factor = 3\n  end"
       scene "${paper_prm}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds-scene/paper-modal-cutoff.prm "p${scene}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds-csv/particles.csv
     "0x_m,y_m,z_m\n0.22,0.22,0.01\n0.25,0.25,0.03\n0.28,0.21,0.05\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds-csv/force.csv
     "5time_s,force_N\n0,0\n5e-5,50\n1e-4,100\n1.5e-4,50\n2e-4,0\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds-csv/measured.csv
     "2frequency_Hz,center_mag_m_s2_N,center_dB,center_phase_rad,force_mag_N_s\n"
     "10,1,0,0.1,0.02\n20,2,6.0206,0.2,0.02\n30,0.5,-6.0206,-3,0.02\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds-csv/measured.uff
     "3    -1\n    58\nmeasured point\nNONE\n16-Dec-26 12:00:00\nNONE\nNONE\n"
     "    4         1    1         0       NONE         3   3       NONE         1   3\n"
     "         6         4         1  2.00000e+01  2.00000e+01  0.00000e+00\n"
     "        18    0    0    0 Frequency            Hz                  \n"
     "        12    0    0    0 Response             m/s^2               \n"
     "        13    0    0    0 Force                N                   \n"
     "         0    0    0    0 NONE                 NONE                \n"
     "   1.00000000000e+00  -5.00000000000e-01   5.00000000000e-01  -2.50000000000e-01\n"
     "   3.33333333333e-01  -1.66666666667e-01   2.50000000000e-01  -1.25000000000e-01\n"
     "    -1\n")
