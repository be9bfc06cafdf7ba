// Line plot of a value against the pose index or the distance travelled (the paper's figs 10-13,
// 17-18). The y axis runs from 0 (or the minimum, if negative) to the maximum plus 5 % headroom, or
// to PlotFigure::y_max when given (small multiples share it), so errors are read against zero; the
// plot is PlotFigure::aspect (0.42 by default) times as tall as it is wide.
#include <algorithm>
#include <cmath>

#include "render/axes.h"
#include "render/bands.h"
#include "render/drawing.h"
#include "render/extent.h"
#include "render/gl_canvas.h"
#include "render/legend.h"
#include "render/style.h"

namespace hallway::render {

namespace {

constexpr double kHeadroom = 0.05;

double x_of(const Series& s, size_t i) { return s.x.empty() ? double(i) : s.x[i]; }
// A series' points: y alone (x = 0, 1, ...), or x and y of one length. draw_plot refuses a series
// whose lengths differ (mismatched_series); the layout reads only the pairs both have.
size_t count(const Series& s) { return s.x.empty() ? s.y.size() : std::min(s.x.size(), s.y.size()); }

// The series whose x and y differ in length, named (empty: none); a plot never drops points.
std::string mismatched_series(const PlotFigure& fig) {
  for (const Series& s : fig.series)
    if (!s.x.empty() && s.x.size() != s.y.size())
      return "plot series '" + s.label + "': " + std::to_string(s.x.size()) + " x values for " +
             std::to_string(s.y.size()) + " y values";
  return "";
}

Extent data_extent(const PlotFigure& fig) {
  Extent e;
  for (const Series& s : fig.series) {
    for (size_t i = 0; i < count(s); ++i) e.add(x_of(s, i), s.y[i]);
  }
  return e;
}

struct Ranges {
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
};

Ranges value_ranges(const Extent& e, double y_max) {
  Ranges r;
  if (!e.valid()) return r;
  if (std::isfinite(y_max) && y_max > std::min(0.0, e.y0)) {  // a shared axis, as given
    r.x0 = e.x0, r.x1 = e.x1;
    if (r.x1 == r.x0) r.x0 -= 1.0, r.x1 += 1.0;
    r.y0 = std::min(0.0, e.y0), r.y1 = y_max;
    return r;
  }
  r.x0 = e.x0, r.x1 = e.x1;
  if (r.x1 == r.x0) r.x0 -= 1.0, r.x1 += 1.0;
  r.y0 = std::min(0.0, e.y0), r.y1 = std::max(0.0, e.y1);
  if (r.y1 == r.y0) r.y1 = r.y0 + 1.0;  // all zero
  const double span = r.y1 - r.y0;
  if (e.y1 > 0.0) r.y1 += kHeadroom * span;
  if (e.y0 < 0.0) r.y0 -= kHeadroom * span;
  return r;
}

std::vector<LegendEntry> plot_legend(const PlotFigure& fig, const Style& style) {
  std::vector<LegendEntry> entries;
  for (const Series& s : fig.series) {
    if (!s.label.empty()) entries.push_back({s.label, s.color, Glyph::kLine, style.font / 6.0});
  }
  return entries;
}

PlotLayout layout_pass(const PlotFigure& fig, const Style& style, int width, int y_labels_w) {
  PlotLayout l;
  const Ranges r = value_ranges(data_extent(fig), fig.y_max);
  l.min_x = r.x0, l.max_x = r.x1, l.min_y = r.y0, l.max_y = r.y1;
  BandSpec spec;
  spec.panel = {0, 0, width, 0};
  spec.title = !fig.title.empty();
  spec.y_labels_w = y_labels_w;
  layout_columns(spec, style, l.bands);
  const PixelRect& p = l.bands.plot;
  spec.legend_h = layout_legend(plot_legend(fig, style), p.x, 0, p.w, style).height;
  const double aspect = std::isfinite(fig.aspect) ? std::clamp(fig.aspect, 0.05, 2.0) : 0.42;
  const int min_lines = aspect >= 0.42 ? 8 : 4;  // a flat strip of small multiples may be lower
  const int plot_h = std::max(min_lines * style.line(), int(std::lround(aspect * p.w)));
  l.height_px = layout_rows(spec, plot_h, style, l.bands);
  l.width_px = width;
  l.x_tick_step = x_tick_step(l.min_x, l.max_x, p.w / (l.max_x - l.min_x), style);
  l.y_tick_step = y_tick_step(l.bands.plot.h / (l.max_y - l.min_y), style);
  return l;
}

int y_labels_width(const PlotLayout& l, const Style& style) {
  return widest_label(make_ticks(l.min_y, l.max_y, l.y_tick_step), style);
}

Axes plot_axes(const PlotLayout& l, const PlotFigure& fig) {
  Axes a;
  a.bands = l.bands;
  const PixelRect& p = l.bands.plot;
  a.x = {l.min_x, l.max_x, double(p.x), double(p.x + p.w)};
  a.y = {l.min_y, l.max_y, double(p.y + p.h), double(p.y)};
  a.x_ticks = make_ticks(l.min_x, l.max_x, l.x_tick_step);
  a.y_ticks = make_ticks(l.min_y, l.max_y, l.y_tick_step);
  a.x_title = fig.x_label;
  a.y_title = fig.y_label;
  return a;
}

bool finite_at(const std::vector<Vec2>& pts, size_t i) {
  return i < pts.size() && std::isfinite(pts[i].x) && std::isfinite(pts[i].y);
}

void draw_series(GlCanvas& canvas, const PlotLayout& l, const Series& s, const Style& style) {
  std::vector<Vec2> pts;
  for (size_t i = 0; i < count(s); ++i) {
    const auto p = l.to_pixel(x_of(s, i), s.y[i]);
    pts.push_back({p[0], p[1]});
  }
  const double w = std::max(2.0, style.font / 8.0);
  for (const auto& piece : clip_polyline(pts, grown(to_box(l.bands.plot), w + 2.0))) {
    canvas.polyline(piece, s.color, w);
  }
  // A point with no finite neighbour would be no line at all: show it as a dot.
  for (size_t i = 0; i < pts.size(); ++i) {
    const bool alone = !(i > 0 && finite_at(pts, i - 1)) && !finite_at(pts, i + 1);
    if (alone && finite_at(pts, i) && contains(to_box(l.bands.plot), pts[i])) {
      canvas.disc(pts[i], 1.5 * w, s.color);
    }
  }
}

}  // namespace

std::array<double, 2> PlotLayout::to_pixel(double x, double y) const {
  const PixelRect& p = bands.plot;
  return {p.x + (x - min_x) / (max_x - min_x) * p.w, p.y + p.h - (y - min_y) / (max_y - min_y) * p.h};
}

PlotLayout plot_layout(const PlotFigure& fig, const FigureOptions& opt) {
  const Style style(opt);
  const int width = std::clamp(opt.width_px, kMinWidthPx, kMaxWidthPx);
  int labels_w = measure_text("0.0", style.label()).w;
  PlotLayout l = layout_pass(fig, style, width, labels_w);
  for (int i = 0; i < 4 && y_labels_width(l, style) > labels_w; ++i) {
    labels_w = y_labels_width(l, style);
    l = layout_pass(fig, style, width, labels_w);
  }
  return l;
}

Drawn draw_plot(const PlotFigure& fig, const FigureOptions& opt) {
  if (std::string bad = mismatched_series(fig); !bad.empty()) return {{}, bad};
  const Style style(opt);
  const PlotLayout l = plot_layout(fig, opt);
  GlCanvas canvas(l.width_px, l.height_px, supersample_for(l.width_px, l.height_px));
  if (!canvas.ok()) return {{}, canvas.error()};
  canvas.clear(opt.background);
  const Axes axes = plot_axes(l, fig);
  draw_grid(canvas, axes, style);
  canvas.set_clip(l.bands.plot);
  for (const Series& s : fig.series) draw_series(canvas, l, s, style);
  canvas.reset_clip();
  std::vector<TextItem> texts;
  draw_axes(canvas, axes, style, texts);
  const PixelRect& leg = l.bands.legend;
  draw_legend(canvas, layout_legend(plot_legend(fig, style), leg.x, leg.y, leg.w, style), style, texts);
  add_title(fig.title, l.bands, style, texts);
  if (!data_extent(fig).valid()) add_no_data(l.bands, style, texts);
  Drawn d;
  d.bgr = canvas.to_bgr();
  draw_texts(d.bgr, texts);
  return d;
}

}  // namespace hallway::render
