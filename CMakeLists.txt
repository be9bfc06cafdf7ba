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
# The figures (render/, headless OpenGL through OSMesa). Off: no OSMesa needed; runs and replays
# write every file but the PNGs and say so, `hallway figures` and `sweep --figure` are refused.
option(HALLWAY_BUILD_RENDER "Build the figures (render/, needs OSMesa)" ON)
# The CARMEN logs the replay tests read (aces/, intel/; ../shared/datasets beside a clone).
set(HALLWAY_DATASETS_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets" CACHE PATH "Folder of the shared CARMEN logs")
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
find_package(nlohmann_json 3.11 CONFIG REQUIRED)  # every JSON file (harness/formats/json.h)
find_package(CLI11 2.1 CONFIG REQUIRED)          # the command line (harness/app/cli.cpp)
find_package(Boost 1.74 REQUIRED)                 # Boost.Random's normal generator (sim/lidar.h), headers
if(HALLWAY_BUILD_RENDER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()

add_subdirectory(localizer)
add_subdirectory(mapping)
add_subdirectory(config)
add_subdirectory(sim)
if(HALLWAY_BUILD_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(harness)
add_subdirectory(tools)

# `cmake --install`: the hallway command and the unit under test, the localizer library with its
# headers (include/hallway/localizer/*.h, included as <hallway/localizer/NAME.h>; they include one
# another by file name, so a project's own localizer/ folder cannot stand in for them) and an
# exported target, so another project writes
#   find_package(hallway 0.1 REQUIRED)
#   target_link_libraries(mine PRIVATE hallway::localizer)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(HALLWAY_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hallway)
install(TARGETS hallway_localizer EXPORT hallwayTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY localizer/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hallway/localizer FILES_MATCHING PATTERN "*.h")
install(TARGETS hallway RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT hallwayTargets NAMESPACE hallway:: DESTINATION ${HALLWAY_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/hallwayConfig.cmake.in ${PROJECT_BINARY_DIR}/hallwayConfig.cmake
                              INSTALL_DESTINATION ${HALLWAY_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hallwayConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hallwayConfig.cmake ${PROJECT_BINARY_DIR}/hallwayConfigVersion.cmake
        DESTINATION ${HALLWAY_INSTALL_CMAKEDIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(HALLWAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
