find_package(Catch2 2.13 CONFIG REQUIRED)
include(Catch)

add_library(hallway_test_main STATIC test_main.cpp)
target_link_libraries(hallway_test_main PUBLIC Catch2::Catch2)

# The tests mirror the source folders (tests/localizer/ tests the localizer, ...); the helpers they
# share sit here. One test executable per library, plus the scenario tests of the harness. CTest labels: `unit`
# (ctest -L unit: every Catch test but whole drives and real logs, the fuzz regressions, the docs,
# the tools' scripts), `scenario` (whole simulated drives: [slow] Catch tests and every scenario's
# bounds), `replay` (the real logs: [real] Catch tests and the replays' bounds), `cluster` (a sweep on a
# one-node Slurm, tests/cluster/). SLOW / REAL: the
# executable has [slow] / [real] tests.
# Each Catch test case is a CTest test that runs it by name; --warn NoTests makes a name that
# matches no case fail instead of passing with nothing run (catch_discover_tests splits a name at
# ';', so a case named "a; b" would otherwise be two tests that run nothing).
set(no_match_fails --warn NoTests)
function(hallway_test name)
  cmake_parse_arguments(T "SLOW;REAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE hallway_test_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HALLWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HALLWAY_DATASETS_DIR="${HALLWAY_DATASETS_DIR}"
    HALLWAY_BINARY="$<TARGET_FILE:hallway>")
  hallway_warnings(${name})
  set(where WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # An executable not marked REAL keeps any [real] test under `unit`, so none is lost.
  if(T_REAL)
    catch_discover_tests(${name} TEST_SPEC "~[slow]~[real]" EXTRA_ARGS ${no_match_fails} ${where}
                         PROPERTIES LABELS unit)
    catch_discover_tests(${name} TEST_SPEC "[real]~[slow]" EXTRA_ARGS ${no_match_fails} ${where}
                         PROPERTIES LABELS replay)
  else()
    catch_discover_tests(${name} TEST_SPEC "~[slow]" EXTRA_ARGS ${no_match_fails} ${where} PROPERTIES LABELS unit)
  endif()
  if(T_SLOW)
    catch_discover_tests(${name} TEST_SPEC "[slow]" EXTRA_ARGS ${no_match_fails} ${where} PROPERTIES LABELS scenario)
  endif()
endfunction()

if(HALLWAY_BUILD_RENDER)
  hallway_test(test_render
    SOURCES render/test_render.cpp render/test_render_trajectory.cpp
    LIBS hallway::render opencv_core opencv_imgcodecs)
endif()

hallway_test(test_logs REAL
  SOURCES harness/test_logs.cpp harness/test_dataset.cpp harness/test_log_faults.cpp
          harness/test_odometry_consistency.cpp
  LIBS hallway::harness)

hallway_test(test_ros_bag REAL
  SOURCES harness/test_ros_bag.cpp harness/test_ros_bag_out.cpp harness/test_ros_bag_records.cpp
  LIBS hallway::harness hallway_ros)

hallway_test(test_sim SLOW
  SOURCES sim/test_sim.cpp sim/test_sim_input.cpp sim/test_sim_faults.cpp sim/test_ray_caster.cpp
  LIBS hallway::sim hallway::harness)

hallway_test(test_harness SLOW
  SOURCES harness/test_harness.cpp harness/test_scenario_input.cpp harness/test_external.cpp harness/test_eval.cpp
          harness/test_route.cpp harness/test_input_limits.cpp harness/test_external_v2.cpp
  LIBS hallway::harness)
# The example external localizer that test_external.cpp runs end to end.
target_compile_definitions(test_harness PRIVATE HALLWAY_EXTERNAL_CSM="$<TARGET_FILE:external_csm>")
add_dependencies(test_harness external_csm)

hallway_test(test_localizer SLOW
  SOURCES localizer/test_localizer.cpp localizer/test_pose2.cpp
  LIBS hallway::localizer)

hallway_test(test_fusion SLOW
  SOURCES localizer/test_localizer_fusion.cpp localizer/test_simulated_scenes.cpp sim/test_localizer_sim.cpp
  LIBS hallway::localizer hallway::sim hallway::harness)

hallway_test(test_outputs
  SOURCES harness/test_outputs.cpp
  LIBS hallway::harness)

hallway_test(test_tracking REAL
  SOURCES localizer/test_tracking.cpp localizer/test_odometry_check.cpp
  LIBS hallway::localizer hallway::sim hallway::harness)

hallway_test(test_global SLOW
  SOURCES localizer/test_global.cpp
  LIBS hallway::localizer hallway::sim hallway::harness)

hallway_test(test_replay
  SOURCES harness/test_replay.cpp harness/test_replay_options.cpp harness/test_per_query.cpp
  LIBS hallway::harness)

hallway_test(test_twin SLOW
  SOURCES harness/test_twin.cpp
  LIBS hallway::harness)

# The key table against the loaders, the committed reference and schemas, and the example files.
hallway_test(test_yaml_keys
  SOURCES config/test_yaml_keys.cpp config/test_yaml_defaults.cpp config/test_yaml_docs.cpp
  LIBS hallway::harness)

# docs/yaml-reference.md and docs/*.schema.json are what hallway_docs prints from the key table.
add_test(NAME docs_up_to_date COMMAND hallway_docs --check ${PROJECT_SOURCE_DIR}/docs)
set_tests_properties(docs_up_to_date PROPERTIES LABELS unit)

hallway_test(test_mapping SLOW
  SOURCES mapping/test_mapping.cpp
  LIBS hallway::localizer hallway::sim hallway::harness)

# Real-log replays: all of ACES and Intel, every variant, and one faulted replay of each (the two
# fused variants under one injected fault), against the bounds of tests/expect/ (exit 0).
function(hallway_replay_test name dataset expect)
  add_test(NAME ${name}
           COMMAND hallway replay ${HALLWAY_DATASETS_DIR}/${dataset}
                   --out ${CMAKE_BINARY_DIR}/replay_results/${name} --no-figures
                   --expect ${PROJECT_SOURCE_DIR}/tests/expect/${expect} --jobs 1 ${ARGN}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # COST: the long tests start first, and the unit tests fill the other slot. --jobs 1: CTest
  # already runs one test per core, and two processes share this machine's cores better than four
  # threads (measured: 4 % against 15 % slower per task).
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 COST 20 LABELS replay)
endfunction()
hallway_replay_test(replay_aces aces replay_aces.yaml)
hallway_replay_test(replay_intel intel replay_intel.yaml)
# README's results table is printed from these two replays' metrics.json, so it cannot go stale.
set_tests_properties(replay_aces replay_intel PROPERTIES FIXTURES_SETUP replay_figures)
add_test(NAME readme_results_up_to_date
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/results_table.py ${CMAKE_BINARY_DIR}/replay_results
                 --check ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(readme_results_up_to_date PROPERTIES FIXTURES_REQUIRED replay_figures LABELS replay)
# The same recording read from its ROS 1 bag (replay --bag): its own bounds (the bag's beam geometry
# and odometry differ from the .clf's; tests/expect/replay_aces_bag.yaml says how).
hallway_replay_test(replay_aces_bag aces replay_aces_bag.yaml --bag ${HALLWAY_DATASETS_DIR}/bags/aces.orig.bag)
hallway_replay_test(replay_aces_dropout aces replay_aces_dropout.yaml
                    --variants csm_linefit,csm_info --beam-dropout 0.5)
hallway_replay_test(replay_intel_every4 intel replay_intel_every4.yaml
                    --variants csm_linefit,csm_info --every 4)
hallway_replay_test(replay_aces_start_offset aces replay_aces_start_offset.yaml
                    --variants csm,csm_linefit,csm_info --start-offset 1,0,20)
hallway_replay_test(replay_aces_unknown_start aces replay_aces_unknown_start.yaml
                    --variants csm,csm_linefit,csm_info --unknown-start)
hallway_replay_test(replay_aces_odometry_reverse aces replay_aces_odometry_reverse.yaml
                    --variants csm,csm_linefit,csm_info --odometry-reverse 300,330)
hallway_replay_test(replay_intel_odometry_reverse intel replay_intel_odometry_reverse.yaml
                    --variants csm,csm_linefit,csm_info --odometry-reverse 600,630)
hallway_replay_test(replay_intel_odometry_freeze intel replay_intel_odometry_freeze.yaml
                    --variants csm,csm_linefit,csm_info --odometry-freeze 900,910)

# Scenario tests: each scenario's expect bounds, asserted through the command line (exit 0), one
# job each (see the replay tests above), the longest first.
foreach(scenario office_loop_kidnap corridor70 corridor70_bare office_loop office_loop_map corridor70_kidnap
                 corridor70_people corridor70_faults corridor70_mapped corridor70_odometry_lies
                 corridor70_fitted office_loop_fitted)
  add_test(NAME scenario_${scenario}
           COMMAND hallway run ${PROJECT_SOURCE_DIR}/scenarios/${scenario}.yaml
                   --out ${CMAKE_BINARY_DIR}/scenario_results --no-figures --jobs 1
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario_${scenario} PROPERTIES TIMEOUT 1200 COST 60 LABELS scenario)
endforeach()

hallway_test(test_disturbances
  SOURCES sim/test_disturbances.cpp
  LIBS hallway::sim hallway::harness)

hallway_test(test_scaling SLOW
  SOURCES harness/test_scaling.cpp
  LIBS hallway::localizer hallway::sim hallway::harness opencv_core opencv_imgproc)

# A sweep in 4 shards under GNU parallel, merged, equals the unsharded sweep byte for byte.
add_test(NAME sweep_shards_parallel COMMAND bash ${PROJECT_SOURCE_DIR}/tests/sweep_shards.sh $<TARGET_FILE:hallway>)
set_tests_properties(sweep_shards_parallel PROPERTIES TIMEOUT 900 COST 30 LABELS scenario)

# The same sweep as a job array on a real one-node Slurm (daemons started and stopped by the
# script; needs root and tools/setup.sh --cluster, else skipped with 77 outside tools/test.sh).
add_test(NAME slurm_sweep COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cluster/slurm_sweep.sh $<TARGET_FILE:hallway>)
set_tests_properties(slurm_sweep PROPERTIES TIMEOUT 600 COST 25 LABELS cluster SKIP_RETURN_CODE 77)

# --junit read by a real XML parser (Python's xml.etree), for a run and a short replay.
add_test(NAME junit_xml
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/junit_check.sh $<TARGET_FILE:hallway> $<TARGET_FILE:external_csm>
                 ${HALLWAY_DATASETS_DIR})
set_tests_properties(junit_xml PROPERTIES TIMEOUT 600 COST 20 LABELS scenario)

# The commit-message rule of tools/check_commits.py (tools/lint.sh REV_RANGE) on a scratch repository.
add_test(NAME commit_messages COMMAND bash ${PROJECT_SOURCE_DIR}/tests/commit_messages.sh)
set_tests_properties(commit_messages PROPERTIES LABELS unit)

# `cmake --install`, then another project's find_package(hallway) and hallway::localizer.
add_test(NAME install_find_package
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install_check.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_find_package PROPERTIES TIMEOUT 300 LABELS install)
