# config/: reading what a user writes (worlds, scenarios, bounds files): the strict YAML reader, the
# key table it reads through, and ConfigError, the one exception for bad input. Below sim/ and
# harness/, so both read YAML without one including the other.
add_library(hallway_config
  input_file.cpp
  yaml_file.cpp
  option_values.cpp
  yaml_keys.cpp
  yaml_reader.cpp
)
add_library(hallway::config ALIAS hallway_config)
target_include_directories(hallway_config PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hallway_config PUBLIC yaml-cpp Eigen3::Eigen PRIVATE hallway::localizer)
hallway_warnings(hallway_config)
hallway_pch(hallway_config <Eigen/Core> <yaml-cpp/yaml.h>)
