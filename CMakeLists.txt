cmake_minimum_required(VERSION 3.25)
project(ukemi VERSION 0.1.0 LANGUAGES CXX)

# Release by default: simulations are unusably slow unoptimized.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(UKEMI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UKEMI_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(UKEMI_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(UKEMI_BUILD_RENDER "Build the EGL renderer (videos)" ON)

# Warnings for our own targets only (third-party headers are SYSTEM includes).
add_library(ukemi_warnings INTERFACE)
target_compile_options(ukemi_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12's -Wrestrict fires on ordinary std::string concatenation at -O2 (libstdc++
# char_traits, GCC bug 105329: a false positive), so it is off for GCC 12 only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(ukemi_warnings INTERFACE -Wno-restrict)
endif()

if(UKEMI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Simbody: ukemi's own Release build of Debian's source package with the armature patch
# (scripts/build_simbody.sh, into a prefix outside the checkout), else Debian's libsimbody-dev.
# Debian's is built without NDEBUG (assertions on, ~1.75x slower) and has no joint armature.
option(UKEMI_SYSTEM_SIMBODY "Use Debian's libsimbody-dev even when ukemi's Release build exists" OFF)
set(UKEMI_CACHE "$ENV{UKEMI_CACHE}" CACHE PATH "Where scripts/build_simbody.sh puts its prefixes")
if(NOT UKEMI_CACHE)
  set(UKEMI_CACHE /var/cache/ukemi)
endif()
file(SHA256 ${CMAKE_CURRENT_SOURCE_DIR}/engine/simbody/armature.patch _patch_sha)
string(SUBSTRING ${_patch_sha} 0 12 UKEMI_SIMBODY_PATCH_TAG)
set(UKEMI_SIMBODY_PREFIX "" CACHE PATH "Prefix of ukemi's Release Simbody (default: found in UKEMI_CACHE)")
if(NOT UKEMI_SYSTEM_SIMBODY AND NOT UKEMI_SIMBODY_PREFIX)
  file(GLOB _prefixes LIST_DIRECTORIES true
       "${UKEMI_CACHE}/simbody-*-release-r1-${UKEMI_SIMBODY_PATCH_TAG}")
  foreach(_p IN LISTS _prefixes)
    if(EXISTS "${_p}/.ukemi-complete")
      set(_found_prefix "${_p}")
    endif()
  endforeach()
  if(_found_prefix)
    set(UKEMI_SIMBODY_PREFIX "${_found_prefix}" CACHE PATH "" FORCE)
  endif()
endif()
if(NOT UKEMI_SYSTEM_SIMBODY AND UKEMI_SIMBODY_PREFIX)
  find_package(Simbody CONFIG REQUIRED PATHS ${UKEMI_SIMBODY_PREFIX} NO_DEFAULT_PATH)
  set(UKEMI_SIMBODY_RELEASE ON)
  message(STATUS "Simbody: ukemi's Release build with the armature patch (${UKEMI_SIMBODY_PREFIX})")
else()
  find_package(Simbody CONFIG REQUIRED)
  set(UKEMI_SIMBODY_RELEASE OFF)
  message(STATUS "Simbody: Debian's system build (${Simbody_DIR}): assertions on, no joint "
                 "armature; run scripts/build_simbody.sh for the Release build")
endif()
find_package(urdfdom CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

enable_testing()
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Paths baked into tests and the tool: where robots/ and scenes/ live, and shared/ beside the repo.
set(UKEMI_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
get_filename_component(UKEMI_SHARED_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared ABSOLUTE)

# In dependency order (cmake/layers.txt): scenario → world → controller → expectations → report.
add_subdirectory(image)
add_subdirectory(engine)
add_subdirectory(controller)
add_subdirectory(dsl)
add_subdirectory(expect)
add_subdirectory(report)
add_subdirectory(report_html)
add_subdirectory(plot)
add_subdirectory(sweep)
add_subdirectory(api)
add_subdirectory(cli)
add_subdirectory(tests)
if(UKEMI_BUILD_BENCH AND NOT UKEMI_SANITIZE)
  add_subdirectory(bench)
endif()

# Install rules, ukemiConfig.cmake and the .deb (docs/library.md).
include(cmake/UkemiInstall.cmake)
