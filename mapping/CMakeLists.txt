# mapping/: making the occupancy grid a localizer is given, from a world's geometry (rasterize.h) or
# from scans at known poses (log_odds_map.h). Only sim/, harness/ and the tests make maps; the unit
# under test (localizer/) is given one.
add_library(hallway_mapping
  log_odds_map.cpp
  rasterize.cpp
)
add_library(hallway::mapping ALIAS hallway_mapping)
target_include_directories(hallway_mapping PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hallway_mapping PUBLIC hallway::localizer)
hallway_warnings(hallway_mapping)
hallway_pch(hallway_mapping <Eigen/Core>)
