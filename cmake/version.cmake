# Writes OUT (a C++ file defining snakesim::SnakesimVersion()) from VERSION and, when SOURCE_DIR is a git
# checkout, `git describe --tags --always --dirty`: "0.1.0" from a release tarball or the .deb's sources,
# "0.1.0 (git 1a2b3c4-dirty)" from a checkout. Run at every build (the target snakesim_version in
# io/CMakeLists.txt); the file is rewritten only when the text changes, so an unchanged tree relinks nothing.
#   cmake -DVERSION=0.1.0 -DSOURCE_DIR=... -DOUT=.../version.cpp -P cmake/version.cmake
set(text "${VERSION}")
find_program(git_program git)
if(git_program AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND ${git_program} -C "${SOURCE_DIR}" describe --tags --always --dirty
                  OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0 AND described)
    set(text "${VERSION} (git ${described})")
  endif()
endif()
set(content "// Written by cmake/version.cmake at build time: do not edit.\n#include \"io/version.h\"\n\nnamespace snakesim {\n\nconst char* SnakesimVersion() { return \"${text}\"; }\nconst char* SnakesimReleaseVersion() { return \"${VERSION}\"; }\n\n}  // namespace snakesim\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT "${old}" STREQUAL "${content}")
  file(WRITE "${OUT}" "${content}")
endif()
