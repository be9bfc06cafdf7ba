// Pieces shared by the trajectory layout and its drawing.
#pragma once

#include <vector>

#include "render/figures.h"
#include "render/legend.h"
#include "render/style.h"

namespace hallway::render {

// Lines and point sets with a label, "start" and "end" when any line has a point, and the scale
// bar (l.scale_bar_m at l.px_per_m) last.
std::vector<LegendEntry> trajectory_legend(const TrajectoryFigure& fig, const TrajectoryLayout& l, const Style& style);

// Lays out one panel of x-extent [x, x + w) starting at row y. With min_height_px > 0 the plot
// grows (letterboxed) so that the panel is at least that tall.
TrajectoryLayout layout_trajectory_panel(const TrajectoryFigure& fig, const Style& style, int x, int w,
                                         int min_height_px, int y = 0);

// The overview alone (trajectory_layout's height_px also counts a zoom panel below it).
TrajectoryLayout trajectory_overview_layout(const TrajectoryFigure& fig, const FigureOptions& opt);

// The zoom window over the overview laid out as `overview`, and the figure its panel draws: the
// window's metres, the lines cut to the route through it, dots where each line is at the peak
// pose, no labels, no start or end markers.
ZoomWindow choose_zoom_window(const TrajectoryFigure& fig, const TrajectoryLayout& overview);
TrajectoryFigure zoom_figure(const TrajectoryFigure& fig, const ZoomWindow& window, const Style& style);

}  // namespace hallway::render
