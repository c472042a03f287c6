# Run at every build (the target graindamp_build_version): writes OUTPUT, a header that
# names this build, and rewrites it only when the name changed, so that only what
# includes it is rebuilt. A checkpoint carries the name and is refused by another build
# (src/coupling/checkpoint.h): another commit, uncommitted changes ("-dirty"), another
# compiler or build type may compute other bits.
#   cmake -DSOURCE_DIR=... -DOUTPUT=... -DVERSION=... -DCOMPILER=... -DBUILD_TYPE=... -P this
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE failed ERROR_QUIET)
if(failed OR commit STREQUAL "")
  set(commit "no-git")
endif()
set(text "// Written by cmake/write_build_version.cmake at build time.\n#pragma once\n#define GRAINDAMP_BUILD_VERSION \"graindamp ${VERSION} ${commit} ${COMPILER} ${BUILD_TYPE}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
