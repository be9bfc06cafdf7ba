# harness/: everything around the unit under test, in rooms; dependencies point down this list
# (formats at the bottom, app at the top). One library, one source group per room.
set(HALLWAY_HARNESS_ROOMS
  # formats/: the files hallway reads and writes (CARMEN logs, dataset folders, TUM/CARMEN
  # trajectories and map_server maps, JSON) and the all-or-nothing output folder
  formats/carmen_log.cpp formats/carmen_writer.cpp formats/csv.cpp formats/dataset.cpp formats/json.cpp formats/staged_dir.cpp formats/trajectory_io.cpp
  # run/: one localizer run over a stream of readings (the run loop, its record and its files, the
  # localizer block of a scenario, external localizers, --jobs)
  run/external_localizer.cpp run/localizer_keys.cpp run/localizer_check_keys.cpp run/localizer_reader.cpp run/localizer_settings.cpp run/parallel.cpp run/run_bag.cpp run/run_files.cpp run/run_loop.cpp
  # eval/: scoring (eqs 11-13, the relation metric, APE), bounds and checks, the one report.md writer
  # and metrics.json's shared blocks, JUnit, kidnaps.csv
  eval/agreement.cpp eval/bounds.cpp eval/junit.cpp eval/kidnaps_file.cpp eval/metrics.cpp eval/relation_metric.cpp eval/replay_expect.cpp eval/replay_metrics.cpp
  eval/report_writer.cpp eval/trajectory_error.cpp
  # simulate/: scenarios (YAML, key table, disturbances), the simulation as a source, `hallway run`
  # and its report, `hallway sweep`
  simulate/scenario.cpp simulate/scenario_disturbance_keys.cpp simulate/scenario_disturbances.cpp
  simulate/scenario_keys.cpp simulate/scenario_robot_keys.cpp simulate/scenario_report.cpp simulate/scenario_runner.cpp simulate/simulation_run.cpp simulate/sweep.cpp simulate/sweep_figure.cpp simulate/sweep_grid.cpp
  # replay/: real logs: `hallway replay` and its report, the keyframe map, injected log faults
  replay/keyframe_map.cpp replay/log_faults.cpp replay/odometry_consistency.cpp replay/replay.cpp replay/replay_report.cpp
  # twin/: a simulation calibrated from a real log (`hallway twin`): the fits, its files, its
  # simulated logs as dataset folders
  twin/twin_dataset.cpp twin/twin_fit.cpp twin/twin_odometry_fit.cpp twin/twin_sensor_fit.cpp twin/twin_writer.cpp
  # bench/: `hallway bench ...`
  bench/bench.cpp bench/keyframe_bench.cpp bench/per_query.cpp bench/pipeline_bench.cpp bench/relocalize_bench.cpp
  bench/scaling_bench.cpp bench/twin_bench.cpp
  # app/: the command line (CLI11) and its commands
  app/bench_commands.cpp app/cli.cpp app/cli_commands.cpp app/replay_options.cpp app/option_values.cpp app/path_checks.cpp
)
# formats/ros_bag.cpp, ros_bag_writer.cpp: ROS 1 bags, read and written with Debian's rosbag_storage (librosbag-dev and the message
# packages of tools/setup.sh). Its own library: ROS's headers are not -Wpedantic/-Wshadow clean, so
# they are SYSTEM includes of this one file, kept out of the harness's unity batches and its PCH.
# rosbag_storage.pc requires a pluginlib.pc that Debian does not ship: the libraries are named here.
set(HALLWAY_ROS_INCLUDES /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils
  /usr/include/ament_index_cpp)
set(HALLWAY_ROS_LIBRARIES rosbag_storage roscpp_serialization rostime cpp_common class_loader console_bridge boost_filesystem
  roslz4 bz2)  # roslz4, bz2: a bag's chunks decompressed for the record check (formats/ros_bag_records.h)
foreach(lib IN LISTS HALLWAY_ROS_LIBRARIES)
  find_library(HALLWAY_ROS_${lib} ${lib} REQUIRED)
endforeach()
find_path(HALLWAY_ROSBAG_INCLUDE rosbag/view.h REQUIRED)
add_library(hallway_ros INTERFACE)  # ROS 1's bag and message headers and libraries (the bag tests write bags)
target_include_directories(hallway_ros SYSTEM INTERFACE ${HALLWAY_ROSBAG_INCLUDE} ${HALLWAY_ROS_INCLUDES})
foreach(lib IN LISTS HALLWAY_ROS_LIBRARIES)
  target_link_libraries(hallway_ros INTERFACE ${HALLWAY_ROS_${lib}})
endforeach()
add_library(hallway_rosbag STATIC formats/ros_bag.cpp formats/ros_bag_records.cpp formats/ros_bag_writer.cpp)
set_target_properties(hallway_rosbag PROPERTIES UNITY_BUILD OFF)
target_include_directories(hallway_rosbag PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hallway_rosbag PUBLIC hallway::localizer PRIVATE hallway_ros)
hallway_warnings(hallway_rosbag)

add_library(hallway_harness ${HALLWAY_HARNESS_ROOMS})
source_group(TREE ${CMAKE_CURRENT_SOURCE_DIR} FILES ${HALLWAY_HARNESS_ROOMS})
add_library(hallway::harness ALIAS hallway_harness)
if(HALLWAY_BUILD_RENDER)
  target_sources(hallway_harness PRIVATE figures/figures.cpp figures/plots.cpp)
  target_link_libraries(hallway_harness PUBLIC hallway::render)
else()
  target_sources(hallway_harness PRIVATE figures/figures_off.cpp)
endif()
target_include_directories(hallway_harness PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_definitions(hallway_harness PRIVATE HALLWAY_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)  # the SIGINT/SIGTERM watcher of staged_dir, --jobs (parallel.h)
target_link_libraries(hallway_harness PUBLIC hallway::localizer hallway::sim nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11 Threads::Threads
  hallway_rosbag)
hallway_warnings(hallway_harness)
hallway_pch(hallway_harness <Eigen/Core> <nlohmann/json.hpp> <yaml-cpp/yaml.h> <filesystem>)

add_executable(hallway app/main.cpp)
target_link_libraries(hallway PRIVATE hallway::harness opencv_core)  # opencv_core: its log level
hallway_warnings(hallway)
