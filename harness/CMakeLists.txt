add_library(hallway_harness
  bench.cpp
  carmen_log.cpp
  cli.cpp
  cli_commands.cpp
  dataset.cpp
  external_localizer.cpp
  junit.cpp
  json.cpp
  keyframe_bench.cpp
  pipeline_bench.cpp
  relocalize_bench.cpp
  scaling_bench.cpp
  keyframe_map.cpp
  localizer_keys.cpp
  localizer_settings.cpp
  log_faults.cpp
  metrics.cpp
  option_values.cpp
  parallel.cpp
  relation_metric.cpp
  replay.cpp
  replay_expect.cpp
  replay_metrics.cpp
  replay_report.cpp
  report.cpp
  run_loop.cpp
  scenario.cpp
  scenario_disturbance_keys.cpp
  scenario_keys.cpp
  scenario_disturbances.cpp
  scenario_runner.cpp
  staged_dir.cpp
  sweep.cpp
  trajectory_io.cpp
)
add_library(hallway::harness ALIAS hallway_harness)
if(HALLWAY_BUILD_RENDER)
  target_sources(hallway_harness PRIVATE figures.cpp)
  target_link_libraries(hallway_harness PUBLIC hallway::render)
else()
  target_sources(hallway_harness PRIVATE figures_off.cpp)
endif()
target_include_directories(hallway_harness PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_definitions(hallway_harness PRIVATE HALLWAY_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)  # the SIGINT/SIGTERM watcher of staged_dir, --jobs (parallel.h)
target_link_libraries(hallway_harness PUBLIC hallway::localizer hallway::sim nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11 Threads::Threads)
hallway_warnings(hallway_harness)
hallway_pch(hallway_harness <Eigen/Core> <nlohmann/json.hpp> <yaml-cpp/yaml.h> <filesystem>)

add_executable(hallway main.cpp)
target_link_libraries(hallway PRIVATE hallway::harness)
hallway_warnings(hallway)
