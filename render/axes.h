// Axes of a figure: linear scales, tick choice that keeps labels apart, and the drawing of the
// frame, ticks, tick labels and axis titles.
#pragma once

#include <string>
#include <vector>

#include "render/figures.h"
#include "render/gl_canvas.h"
#include "render/style.h"
#include "render/text.h"

namespace hallway::render {

// Maps [lo, hi] linearly onto [px_lo, px_hi]; for a y axis px_lo is the bottom row (> px_hi).
struct AxisScale {
  double lo = 0.0, hi = 1.0;
  double px_lo = 0.0, px_hi = 1.0;
  double to_px(double v) const { return px_lo + (v - lo) / (hi - lo) * (px_hi - px_lo); }
};

struct AxisTicks {
  double step = 1.0;
  std::vector<double> values;
  std::vector<std::string> labels;
};

AxisTicks make_ticks(double lo, double hi, double step);
int widest_label(const AxisTicks& ticks, const Style& style);
// A step whose x tick labels, at px_per_unit, keep at least one font of space between them.
double x_tick_step(double lo, double hi, double px_per_unit, const Style& style);
// A step that keeps y tick labels (one text row each) apart.
double y_tick_step(double px_per_unit, const Style& style);

struct Axes {
  FigureBands bands;
  AxisScale x, y;
  AxisTicks x_ticks, y_ticks;
  std::string x_title, y_title;
};

// Light lines at the y ticks, drawn under the data.
void draw_grid(GlCanvas& canvas, const Axes& axes, const Style& style);
// Frame, outward ticks and their labels, axis titles; drawn over the data.
void draw_axes(GlCanvas& canvas, const Axes& axes, const Style& style, std::vector<TextItem>& texts);
void draw_x_axis(GlCanvas& canvas, const Axes& axes, const Style& style, std::vector<TextItem>& texts);

// The figure's title, centred in its band and shortened to fit.
void add_title(const std::string& title, const FigureBands& bands, const Style& style, std::vector<TextItem>& texts);
// "no data" in the middle of the plot, so an empty figure is not mistaken for a broken one.
void add_no_data(const FigureBands& bands, const Style& style, std::vector<TextItem>& texts);

}  // namespace hallway::render
