cmake_minimum_required(VERSION 3.20)
project(snakesim LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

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
snakesim_require_package(GTest libgtest-dev)
snakesim_require_package(Threads libc6-dev)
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
add_subdirectory(bench)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
