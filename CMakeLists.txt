cmake_minimum_required(VERSION 3.20)
project(hallway VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  message(STATUS "No build type given; hallway is meant to be built with -DCMAKE_BUILD_TYPE=Release")
endif()

option(HALLWAY_WERROR "Treat compiler warnings as errors" OFF)
option(HALLWAY_BUILD_TESTS "Build the Catch2 tests" ON)
# The libFuzzer targets (clang only; tools/fuzz.sh sets it with the sanitizer flags).
option(HALLWAY_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)

# Precompiled third-party headers, per library: Eigen/Core reaches nearly every file through
# localizer/pose2.h, and the harness's files parse nlohmann-json and yaml-cpp; parsing them once per
# library instead of once per file shortens the build (CI runs two builds). Off: plain includes.
option(HALLWAY_PCH "Precompile the heavy third-party headers of each library" ON)
function(hallway_pch target)
  if(HALLWAY_PCH)
    target_precompile_headers(${target} PRIVATE <algorithm> <cmath> <functional> <map> <memory> <string> <vector>
                              ${ARGN})
  endif()
endfunction()

# Warnings are set per target, never globally.
function(hallway_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(HALLWAY_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(box2d CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)  # every JSON file (harness/json.h)
find_package(CLI11 2.1 CONFIG REQUIRED)          # the command line (harness/cli.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_subdirectory(localizer)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(harness)
add_subdirectory(tools)

if(HALLWAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
