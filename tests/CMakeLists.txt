find_package(Catch2 2.13 CONFIG REQUIRED)
include(Catch)

add_library(hallway_test_main STATIC test_main.cpp)
target_link_libraries(hallway_test_main PUBLIC Catch2::Catch2)

# One test executable per library, plus the scenario tests of the harness.
function(hallway_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE hallway_test_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HALLWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HALLWAY_BINARY="$<TARGET_FILE:hallway>")
  hallway_warnings(${name})
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

hallway_test(test_render
  SOURCES test_render.cpp
  LIBS hallway::render opencv_core opencv_imgcodecs)

hallway_test(test_logs
  SOURCES test_logs.cpp
  LIBS hallway::harness)

hallway_test(test_sim
  SOURCES test_sim.cpp
  LIBS hallway::sim hallway::harness)

hallway_test(test_harness
  SOURCES test_harness.cpp
  LIBS hallway::harness)

hallway_test(test_localizer
  SOURCES test_localizer.cpp
  LIBS hallway::localizer hallway::sim hallway::harness)

hallway_test(test_fusion
  SOURCES test_localizer_fusion.cpp
  LIBS hallway::localizer hallway::sim hallway::harness)

hallway_test(test_tracking
  SOURCES test_tracking.cpp
  LIBS hallway::localizer hallway::sim hallway::harness)

hallway_test(test_replay
  SOURCES test_replay.cpp
  LIBS hallway::harness)

hallway_test(test_mapping
  SOURCES test_mapping.cpp
  LIBS hallway::localizer hallway::sim hallway::harness)

# Real-log replay: all of ACES, every variant, the bounds of tests/expect/replay_aces.yaml (exit 0).
add_test(NAME replay_aces
         COMMAND hallway replay ${PROJECT_SOURCE_DIR}/../shared/datasets/aces
                 --out ${CMAKE_BINARY_DIR}/replay_results --no-figures
                 --expect ${PROJECT_SOURCE_DIR}/tests/expect/replay_aces.yaml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(replay_aces PROPERTIES TIMEOUT 900)

# Scenario tests: each scenario's expect bounds, asserted through the command line (exit 0).
foreach(scenario corridor70 corridor70_bare office_loop office_loop_map)
  add_test(NAME scenario_${scenario}
           COMMAND hallway run ${PROJECT_SOURCE_DIR}/scenarios/${scenario}.yaml
                   --out ${CMAKE_BINARY_DIR}/scenario_results --no-figures
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario_${scenario} PROPERTIES TIMEOUT 1200)
endforeach()
