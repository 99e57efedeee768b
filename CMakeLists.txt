cmake_minimum_required(VERSION 3.20)
# The version (io/version.h; CHANGELOG.md): bumped with each release, `git describe` added at build time.
project(snakesim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

# ccache (Debian `ccache`) when it is installed: a rebuild after a pull, or of a second worktree, reuses the
# objects of files that did not change. -DSNAKESIM_CCACHE=OFF turns it off.
option(SNAKESIM_CCACHE "Compile through ccache when it is installed" ON)
find_program(SNAKESIM_CCACHE_PROGRAM ccache)
if(SNAKESIM_CCACHE AND SNAKESIM_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${SNAKESIM_CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SNAKESIM_CCACHE_PROGRAM})
endif()

option(SNAKESIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SNAKESIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian package; a missing one stops the configure step with its package name.
macro(snakesim_require_package pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "snakesim needs ${pkg}: install the Debian package '${debian}' (apt-get install ${debian})")
  endif()
endmacro()

snakesim_require_package(Eigen3 libeigen3-dev)
snakesim_require_package(box2d libbox2d-dev)
snakesim_require_package(nlohmann_json nlohmann-json3-dev)
snakesim_require_package(CLI11 libcli11-dev)
snakesim_require_package(fmt libfmt-dev)
snakesim_require_package(glfw3 libglfw3-dev)
snakesim_require_package(Threads libc6-dev)
snakesim_require_package(HDF5 libhdf5-dev COMPONENTS C)  # trace.h5 (io/trace_h5.h)
find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "snakesim needs pkg-config: install the Debian package 'pkg-config'")
endif()
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
if(NOT IMGUI_FOUND)
  message(FATAL_ERROR "snakesim needs Dear ImGui: install the Debian package 'libimgui-dev'")
endif()
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
if(NOT OSMESA_FOUND)
  message(FATAL_ERROR "snakesim needs OSMesa: install the Debian package 'libosmesa6-dev'")
endif()
pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo)  # figure files: PNG, SVG, PDF (figure/cairo_figure.h)
if(NOT CAIRO_FOUND)
  message(FATAL_ERROR "snakesim needs cairo: install the Debian package 'libcairo2-dev'")
endif()
if(NOT EXISTS /usr/include/stb/stb_image_write.h)
  message(FATAL_ERROR "snakesim needs stb_image_write.h: install the Debian package 'libstb-dev'")
endif()

set(SNAKESIM_WARNINGS -Wall -Wextra)

# The test executable and the app are compiled a few files at a time (CMake's unity build): their files
# each include GoogleTest or CLI11, Eigen and nlohmann::json, whose inline code every file otherwise
# compiles again (tests: 28 files, app: 14). Measured with the sanitizer flags of scripts/test_sanitize.sh:
# the 14 app files take ~20 s each one by one, 48 s as one. -DSNAKESIM_UNITY=OFF compiles them one by one
# (a faster rebuild after editing one file).
option(SNAKESIM_UNITY "Compile the tests and the app as unity batches" ON)
function(snakesim_unity target batch)
  if(SNAKESIM_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
  endif()
endfunction()

add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(session)
add_subdirectory(batch)
add_subdirectory(figure)
# The optional parts, each AUTO, ON or OFF: AUTO (the default) builds the part when its Debian packages are
# installed and otherwise says which packages would add it; ON requires them (scripts/test.sh and CI); OFF
# leaves the part out. scripts/run.sh needs neither: it builds the executable alone.
#   SNAKESIM_PYTHON: the Python module `snakesim` (python/CMakeLists.txt). OFF by default under the
#     sanitizers: an ASan-built extension cannot be loaded by a python3 that is not.
#   SNAKESIM_TESTS: the test binaries and the ctest tests (tests/CMakeLists.txt).
if(SNAKESIM_SANITIZE)
  set(SNAKESIM_PYTHON OFF CACHE STRING "Build the Python module snakesim (pybind11, numpy): AUTO, ON or OFF")
else()
  set(SNAKESIM_PYTHON AUTO CACHE STRING "Build the Python module snakesim (pybind11, numpy): AUTO, ON or OFF")
endif()
set(SNAKESIM_TESTS AUTO CACHE STRING "Build the tests (GoogleTest, pytest, mkdocs...): AUTO, ON or OFF")
set_property(CACHE SNAKESIM_PYTHON PROPERTY STRINGS AUTO ON OFF)
set_property(CACHE SNAKESIM_TESTS PROPERTY STRINGS AUTO ON OFF)
# A missing package of an optional part: fatal when the part is ON, otherwise a note and the part is left out
# (the variable becomes OFF for the rest of the configure). A macro, so that return() leaves the caller's file.
macro(snakesim_optional_missing part what packages)
  if(${part} STREQUAL "AUTO")
    message(STATUS "snakesim: ${part} is AUTO and ${what} is missing, so it is left out: install the Debian "
                   "package(s) '${packages}' (apt-get install ${packages}, or bash scripts/setup.sh)")
    set(${part} OFF)
    set(${part} OFF PARENT_SCOPE)
    return()
  else()
    message(FATAL_ERROR "snakesim (${part}=${${part}}) needs ${what}: install the Debian package(s) "
                        "'${packages}' (apt-get install ${packages}, or bash scripts/setup.sh)")
  endif()
endmacro()
if(SNAKESIM_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(bench)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
# The libraries in unity batches too: their files share Eigen, nlohmann::json and fmt, whose headers are most
# of each file's compile time (the first build of `snakesim` is what scripts/run.sh waits for). Not
# snakesim_headless: its files include OSMesa's GL headers, which clash with the imgl3w loader in one unit.
foreach(lib snakesim_sim snakesim_io snakesim_session snakesim_batch snakesim_figure snakesim_ui
            snakesim_bench)
  snakesim_unity(${lib} 8)
endforeach()
include(cmake/package.cmake)

# The scripts the tests run (scripts/gen_docs.py, scripts/reproduction.py): the module's interpreter, or python3.
if(SNAKESIM_PYTHON_EXECUTABLE)
  set(SNAKESIM_PYTHON_EXECUTABLE_OR_PYTHON3 ${SNAKESIM_PYTHON_EXECUTABLE})
else()
  find_program(SNAKESIM_PYTHON_EXECUTABLE_OR_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
endif()
if(SNAKESIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
message(STATUS "snakesim ${PROJECT_VERSION}: Python module ${SNAKESIM_PYTHON}, tests ${SNAKESIM_TESTS}")
