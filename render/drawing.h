// The figure drawers behind the write_*_png functions: each returns the finished BGR image (GL
// drawing, then text), or why it could not be drawn.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "render/figures.h"

namespace hallway::render {

struct Drawn {
  cv::Mat bgr;
  std::string error;
};

Drawn draw_trajectory_panels(const std::vector<TrajectoryFigure>& panels, const FigureOptions& opt);
// One figure, with its zoom panel below when the compared estimates overlap.
Drawn draw_trajectory(const TrajectoryFigure& fig, const FigureOptions& opt);
Drawn draw_plot(const PlotFigure& fig, const FigureOptions& opt);
Drawn draw_strip(const StripFigure& fig, const FigureOptions& opt);

}  // namespace hallway::render
