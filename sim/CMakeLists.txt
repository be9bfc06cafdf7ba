add_library(hallway_sim
  disturbances.cpp
  kobuki.cpp
  mapping_drive.cpp
  lidar.cpp
  map_server.cpp
  path_tracker.cpp
  ray_caster.cpp
  simulation.cpp
  wheel_odometry.cpp
  world.cpp
  world_keys.cpp
  world_loader.cpp
)
add_library(hallway::sim ALIAS hallway_sim)
target_include_directories(hallway_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# OpenCV's imgcodecs reads map_server images (PGM/PNG) for map worlds.
target_link_libraries(hallway_sim PUBLIC hallway::localizer hallway::mapping hallway::config box2d::box2d yaml-cpp Eigen3::Eigen
                                         Boost::headers
                                  PRIVATE opencv_core opencv_imgcodecs)
hallway_warnings(hallway_sim)
hallway_pch(hallway_sim <Eigen/Core> <box2d/box2d.h> <yaml-cpp/yaml.h>)
