add_library(hallway_render
  axes.cpp
  bands.cpp
  extent.cpp
  figures.cpp
  geometry.cpp
  gl_canvas.cpp
  legend.cpp
  map_image.cpp
  markers.cpp
  plot_figure.cpp
  png_file.cpp
  strip_figure.cpp
  text.cpp
  ticks.cpp
  trajectory_figure.cpp
  trajectory_layout.cpp
  trajectory_zoom.cpp
)
add_library(hallway::render ALIAS hallway_render)
target_include_directories(hallway_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hallway_render PRIVATE PkgConfig::OSMESA opencv_core opencv_imgproc opencv_imgcodecs)
hallway_warnings(hallway_render)
hallway_pch(hallway_render <opencv2/core.hpp>)
