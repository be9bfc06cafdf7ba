add_library(hallway_localizer
  correlative_scan_matcher.cpp
  branch_and_bound.cpp
  global_localization.cpp
  global_search.cpp
  environment_measure.cpp
  geometry.cpp
  icp_matcher.cpp
  laser_scan.cpp
  distance_transform.cpp
  likelihood_field.cpp
  occupancy_grid.cpp
  pose_fusion.cpp
  pose_refinement.cpp
  ransac_line_fit.cpp
  recovery.cpp
  scan_segmentation.cpp
  tracking.cpp
  variants.cpp
  weighted_line_fit.cpp
)
add_library(hallway::localizer ALIAS hallway_localizer)
set_target_properties(hallway_localizer PROPERTIES EXPORT_NAME localizer)  # hallway::localizer when installed
target_include_directories(hallway_localizer PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# The unit under test depends on Eigen and OpenCV's imgproc (ICP's nearest-surface labels) only.
target_link_libraries(hallway_localizer PUBLIC Eigen3::Eigen PRIVATE opencv_core opencv_imgproc)
hallway_warnings(hallway_localizer)
hallway_pch(hallway_localizer <Eigen/Core> <opencv2/core.hpp>)
