// Trajectory figure layout. Equal metres per pixel on x and y; the whole map (or, without a map,
// every line and point) is visible. The plot's height follows the data's aspect ratio, clamped:
// at least 8 text rows (a 70 m x 2 m corridor gets bands of empty space above and below, i.e. it
// is letterboxed) and at most 1.25 x its width (a tall narrow map is pillarboxed instead).
#include <algorithm>
#include <cmath>

#include "render/axes.h"
#include "render/bands.h"
#include "render/extent.h"
#include "render/map_image.h"
#include "render/markers.h"
#include "render/ticks.h"
#include "render/trajectory_parts.h"

namespace hallway::render {

namespace {

Extent map_extent(const GridLayer& map) {
  Extent e;
  if (!has_map(map) || !check_map(map).empty()) return e;
  e.add(map.origin_x_m, map.origin_y_m);
  e.add(map.origin_x_m + map.width * map.resolution_m, map.origin_y_m + map.height * map.resolution_m);
  return e;
}

// With a map, lines may stray a little beyond it (a quarter of its span, at least 2 m) before the
// view stops following them, so that one diverged estimate cannot shrink the map to a dot.
Extent view_extent(const TrajectoryFigure& fig) {
  if (fig.view.valid()) return {fig.view.x0_m, fig.view.y0_m, fig.view.x1_m, fig.view.y1_m};
  Extent data;
  for (const Polyline& l : fig.lines) data.add(l.points_m);
  for (const PointSet& p : fig.points) data.add(p.points_m);
  const Extent map = map_extent(fig.map);
  if (!map.valid()) return data.valid() ? padded(data, 0.05, 1.0) : Extent{-2, -1, 2, 1};
  Extent view = map;
  if (data.valid()) {
    Extent limit = map;
    const double gx = std::max(2.0, 0.25 * map.width()), gy = std::max(2.0, 0.25 * map.height());
    limit.x0 -= gx, limit.x1 += gx, limit.y0 -= gy, limit.y1 += gy;
    view.add(clamped(data, limit));
  }
  return padded(view, 0.01, 0.5);
}

int count_ticks(double lo, double hi, double step) { return int(tick_values(lo, hi, step).size()); }

struct Scale {
  int plot_h = 1;
  double px_per_m = 1.0;
};

Scale choose_scale(const Extent& view, int plot_w, const Style& style) {
  Scale s;
  s.px_per_m = plot_w / view.width();
  const double natural_h = view.height() * s.px_per_m;
  const double low = std::max(8.0 * style.line(), plot_w / 8.0);
  const double high = std::max(low, 1.25 * plot_w);
  if (natural_h > high) s.px_per_m = high / view.height();
  s.plot_h = int(std::lround(std::clamp(natural_h, low, high)));
  return s;
}

// The metres shown by the plot: the view, centred, stretched to the plot's pixels.
void set_visible_range(TrajectoryLayout& l, const Extent& view) {
  const PixelRect& p = l.bands.plot;
  const double cx = (view.x0 + view.x1) / 2, cy = (view.y0 + view.y1) / 2;
  l.min_x_m = cx - p.w / (2 * l.px_per_m), l.max_x_m = cx + p.w / (2 * l.px_per_m);
  l.min_y_m = cy - p.h / (2 * l.px_per_m), l.max_y_m = cy + p.h / (2 * l.px_per_m);
}

// Same tick step on both axes unless that leaves the (short) y axis with fewer than three ticks.
void set_ticks(TrajectoryLayout& l, const Style& style) {
  l.x_tick_step_m = x_tick_step(l.min_x_m, l.max_x_m, l.px_per_m, style);
  l.y_tick_step_m = l.x_tick_step_m;
  if (count_ticks(l.min_y_m, l.max_y_m, l.y_tick_step_m) < 3) {
    l.y_tick_step_m = std::min(l.x_tick_step_m, y_tick_step(l.px_per_m, style));
  }
}

TrajectoryLayout layout_pass(const TrajectoryFigure& fig, const Style& style, int x, int y, int w, int min_height_px,
                             int y_labels_w) {
  TrajectoryLayout l;
  const Extent view = view_extent(fig);
  BandSpec spec;
  spec.panel = {x, y, w, 0};
  spec.title = !fig.title.empty();
  spec.y_labels_w = y_labels_w;
  layout_columns(spec, style, l.bands);
  Scale s = choose_scale(view, l.bands.plot.w, style);
  l.px_per_m = s.px_per_m;
  // A fifth of the plot's width at most, so it reads as a ruler and not as an axis.
  l.scale_bar_m = nice_step_at_most(l.bands.plot.w / 5.0 / l.px_per_m);
  const auto legend = trajectory_legend(fig, l, style);
  spec.legend_h = layout_legend(legend, l.bands.plot.x, 0, l.bands.plot.w, style).height;
  const int natural_h = layout_rows(spec, s.plot_h, style, l.bands);
  if (min_height_px > natural_h) {
    s.plot_h += min_height_px - natural_h;
    layout_rows(spec, s.plot_h, style, l.bands);
  }
  l.width_px = x + w;
  l.height_px = y + l.bands.panel.h;
  set_visible_range(l, view);
  set_ticks(l, style);
  const PixelRect& band = l.bands.legend;
  for (const LegendPlace& p : layout_legend(legend, band.x, band.y, band.w, style).places) {
    const int x0 = int(std::floor(p.swatch.x0)), y0 = int(std::floor(p.swatch.y0));
    const int x1 = int(std::ceil(p.swatch.x1)), y1 = int(std::ceil(p.swatch.y1));
    l.legend.push_back({p.entry.label, p.entry.color, {x0, y0, x1 - x0, y1 - y0}});
  }
  return l;
}

int y_labels_width(const TrajectoryLayout& l, const Style& style) {
  return widest_label(make_ticks(l.min_y_m, l.max_y_m, l.y_tick_step_m), style);
}

}  // namespace

std::array<double, 2> TrajectoryLayout::to_pixel(double x_m, double y_m) const {
  return {bands.plot.x + (x_m - min_x_m) * px_per_m, bands.plot.y + bands.plot.h - (y_m - min_y_m) * px_per_m};
}

std::vector<LegendEntry> trajectory_legend(const TrajectoryFigure& fig, const TrajectoryLayout& l, const Style& style) {
  std::vector<LegendEntry> entries;
  bool any_line = false;
  for (const Polyline& line : fig.lines) {
    Extent e;
    e.add(line.points_m);
    any_line = any_line || e.valid();
    if (!line.label.empty()) entries.push_back({line.label, line.color, Glyph::kLine, line.width_px});
  }
  for (const PointSet& p : fig.points) {
    if (!p.label.empty()) entries.push_back({p.label, p.color, Glyph::kDisc, p.radius_px});
  }
  if (any_line && fig.start_end_markers) {
    const double r = marker_radius_px(2.0, style);
    entries.push_back({"start", style.neutral, Glyph::kStart, r});
    entries.push_back({"end", style.neutral, Glyph::kEnd, r});
  }
  const std::string bar = format_tick(l.scale_bar_m, decimals_for_step(l.scale_bar_m)) + " m";
  entries.push_back({bar, style.axis, Glyph::kScaleBar, l.scale_bar_m * l.px_per_m});
  return entries;
}

// The y tick labels' width feeds back into the plot's width and so into the scale: repeat with
// the widest labels seen until they fit (widths only grow, so this settles within a few passes).
TrajectoryLayout layout_trajectory_panel(const TrajectoryFigure& fig, const Style& style, int x, int w,
                                         int min_height_px, int y) {
  int labels_w = measure_text("-10", style.label()).w;
  TrajectoryLayout l = layout_pass(fig, style, x, y, w, min_height_px, labels_w);
  for (int i = 0; i < 4 && y_labels_width(l, style) > labels_w; ++i) {
    labels_w = y_labels_width(l, style);
    l = layout_pass(fig, style, x, y, w, min_height_px, labels_w);
  }
  return l;
}

TrajectoryLayout trajectory_overview_layout(const TrajectoryFigure& fig, const FigureOptions& opt) {
  const int w = std::clamp(opt.width_px, kMinWidthPx, kMaxWidthPx);
  return layout_trajectory_panel(fig, Style(opt), 0, w, 0);
}

TrajectoryLayout trajectory_layout(const TrajectoryFigure& fig, const FigureOptions& opt) {
  TrajectoryLayout l = trajectory_overview_layout(fig, opt);
  const TrajectoryZoom zoom = trajectory_zoom_layout(fig, opt);
  if (zoom.window.shown) l.height_px = zoom.panel.height_px;
  return l;
}

std::vector<TrajectoryLayout> trajectory_panels_layout(const std::vector<TrajectoryFigure>& panels,
                                                       const FigureOptions& opt) {
  std::vector<TrajectoryLayout> layouts;
  if (panels.empty()) return layouts;
  const Style style(opt);
  const int total = std::clamp(opt.width_px, kMinWidthPx, kMaxWidthPx);
  const int n = int(panels.size());
  auto panel_x = [&](int i) { return int(std::lround(double(total) * i / n)); };
  int height = 0;
  for (int i = 0; i < n; ++i) {
    const int x = panel_x(i), w = panel_x(i + 1) - x;
    height = std::max(height, layout_trajectory_panel(panels[i], style, x, w, 0).height_px);
  }
  for (int i = 0; i < n; ++i) {
    const int x = panel_x(i), w = panel_x(i + 1) - x;
    layouts.push_back(layout_trajectory_panel(panels[i], style, x, w, height));
    layouts.back().width_px = total;
  }
  return layouts;
}

}  // namespace hallway::render
