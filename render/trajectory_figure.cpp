// Trajectory figure drawing (the paper's figs 8, 9, 14, 16): map, points, lines, start and end
// markers, then axes, scale bar and legend over them, then text; and the zoom panel below
// (trajectory_zoom.cpp says why a zoom). Points go under the lines: they are reference dots
// (keyframes), and an estimate hidden under them could not be judged against them.
#include <algorithm>
#include <cmath>
#include <utility>

#include "render/axes.h"
#include "render/drawing.h"
#include "render/gl_canvas.h"
#include "render/map_image.h"
#include "render/markers.h"
#include "render/text.h"
#include "render/trajectory_parts.h"

namespace hallway::render {

namespace {

Vec2 pixel(const TrajectoryLayout& l, const std::array<double, 2>& p) {
  const auto px = l.to_pixel(p[0], p[1]);
  return {px[0], px[1]};
}

void draw_map(GlCanvas& canvas, const TrajectoryLayout& l, const GridLayer& map, const FigureOptions& opt) {
  if (!has_map(map)) return;
  // Cells smaller than a rendered pixel are pooled first; see map_image.
  const double cell_px = map.resolution_m * l.px_per_m * canvas.supersample();
  const int pool = cell_px >= 1.0 ? 1 : int(std::ceil(1.0 / cell_px));
  const RgbImage img = map_image(map, opt, pool);
  const double span = pool * map.resolution_m;
  const Vec2 lo = pixel(l, {map.origin_x_m, map.origin_y_m});
  const Vec2 hi = pixel(l, {map.origin_x_m + img.width * span, map.origin_y_m + img.height * span});
  canvas.image(img, {lo.x, hi.y, hi.x, lo.y});
}

std::vector<Vec2> pixels(const TrajectoryLayout& l, const std::vector<std::array<double, 2>>& pts) {
  std::vector<Vec2> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(pixel(l, p));
  return out;
}

const std::array<double, 2>* first_finite(const std::vector<std::array<double, 2>>& pts, bool from_end) {
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[from_end ? pts.size() - 1 - i : i];
    if (std::isfinite(p[0]) && std::isfinite(p[1])) return &p;
  }
  return nullptr;
}

void draw_lines(GlCanvas& canvas, const TrajectoryLayout& l, const TrajectoryFigure& fig) {
  for (const Polyline& line : fig.lines) {
    const double w = std::clamp(double(line.width_px), 0.5, 20.0);
    const Box clip = grown(to_box(l.bands.plot), w + 2.0);
    for (const auto& piece : clip_polyline(pixels(l, line.points_m), clip)) {
      canvas.polyline(piece, line.color, w);
    }
  }
}

void draw_points(GlCanvas& canvas, const TrajectoryLayout& l, const TrajectoryFigure& fig) {
  for (const PointSet& set : fig.points) {
    const double r = std::clamp(double(set.radius_px), 0.5, 30.0);
    const Box clip = grown(to_box(l.bands.plot), r);
    for (const Vec2& p : pixels(l, set.points_m)) {
      if (contains(clip, p)) canvas.disc(p, r, set.color);
    }
  }
}

void draw_markers(GlCanvas& canvas, const TrajectoryLayout& l, const TrajectoryFigure& fig, const Style& style) {
  for (const Polyline& line : fig.lines) {
    const double r = marker_radius_px(std::clamp(double(line.width_px), 0.5, 20.0), style);
    const Box clip = grown(to_box(l.bands.plot), r + 2.0);
    const auto* start = first_finite(line.points_m, false);
    const auto* end = first_finite(line.points_m, true);
    if (end != nullptr && contains(clip, pixel(l, *end))) {
      draw_end_marker(canvas, pixel(l, *end), line.color, r, style);
    }
    if (start != nullptr && contains(clip, pixel(l, *start))) {
      draw_start_marker(canvas, pixel(l, *start), line.color, r, style);
    }
  }
}

Axes trajectory_axes(const TrajectoryLayout& l, const TrajectoryFigure& fig) {
  Axes a;
  a.bands = l.bands;
  const PixelRect& p = l.bands.plot;
  a.x = {l.min_x_m, l.max_x_m, double(p.x), double(p.x + p.w)};
  a.y = {l.min_y_m, l.max_y_m, double(p.y + p.h), double(p.y)};
  a.x_ticks = make_ticks(l.min_x_m, l.max_x_m, l.x_tick_step_m);
  a.y_ticks = make_ticks(l.min_y_m, l.max_y_m, l.y_tick_step_m);
  a.x_title = fig.x_title;
  a.y_title = fig.y_title;
  return a;
}

bool has_data(const TrajectoryFigure& fig) {
  for (const Polyline& l : fig.lines)
    if (first_finite(l.points_m, false) != nullptr) return true;
  for (const PointSet& p : fig.points)
    if (first_finite(p.points_m, false) != nullptr) return true;
  return has_map(fig.map);
}

void draw_panel(GlCanvas& canvas, const TrajectoryLayout& l, const TrajectoryFigure& fig, const FigureOptions& opt,
                std::vector<TextItem>& texts) {
  const Style style(opt);
  canvas.set_clip(l.bands.plot);
  draw_map(canvas, l, fig.map, opt);
  draw_points(canvas, l, fig);
  draw_lines(canvas, l, fig);
  if (fig.start_end_markers) draw_markers(canvas, l, fig, style);
  canvas.reset_clip();
  draw_axes(canvas, trajectory_axes(l, fig), style, texts);
  const PixelRect& leg = l.bands.legend;
  draw_legend(canvas, layout_legend(trajectory_legend(fig, l, style), leg.x, leg.y, leg.w, style), style, texts);
  add_title(fig.title, l.bands, style, texts);
  if (!has_data(fig)) add_no_data(l.bands, style, texts);
}

std::string check_panels(const std::vector<TrajectoryFigure>& panels, const FigureOptions& opt) {
  if (panels.empty()) return "no trajectory panels to draw";
  for (const TrajectoryFigure& f : panels) {
    const std::string why = check_map(f.map);
    if (!why.empty()) return "figure '" + f.title + "': " + why;
  }
  if (opt.width_px / int(panels.size()) < kMinWidthPx) {
    return std::to_string(panels.size()) +
           " panels need width_px >= " + std::to_string(kMinWidthPx * int(panels.size()));
  }
  return "";
}

// The zoom's window on the overview: a dark frame turned with the route, at least about two
// fonts across, so that a window of centimetres on a long route still shows, and is not lost in a
// start or end marker.
void draw_zoom_box(GlCanvas& canvas, const TrajectoryLayout& l, const ZoomWindow& zoom, const Style& style) {
  const ViewBox& v = zoom.view;
  const double w = std::max(2.0, style.font / 8.0), min_half_m = std::max(1.5 * w + 2.0, 0.9 * style.font) / l.px_per_m;
  const double cx = (v.x0_m + v.x1_m) / 2, cy = (v.y0_m + v.y1_m) / 2;
  const double hx = std::max(min_half_m, (v.x1_m - v.x0_m) / 2), hy = std::max(min_half_m, (v.y1_m - v.y0_m) / 2);
  std::vector<Vec2> corners;
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}}) {
    const auto m = zoom.to_map(cx + sx * hx, cy + sy * hy);
    corners.push_back(pixel(l, m));
  }
  canvas.set_clip(l.bands.plot);
  canvas.polyline(corners, style.marker_outline, w);
  canvas.reset_clip();
}

// Each figure i drawn at layouts[i] on one canvas `height` tall; the first gets the zoom box.
Drawn draw_on_canvas(const std::vector<TrajectoryFigure>& figs, const std::vector<TrajectoryLayout>& layouts,
                     int height, const FigureOptions& opt, const ZoomWindow* zoom) {
  GlCanvas canvas(opt.width_px, height, supersample_for(opt.width_px, height));
  if (!canvas.ok()) return {{}, canvas.error()};
  canvas.clear(opt.background);
  std::vector<TextItem> texts;
  for (size_t i = 0; i < figs.size(); ++i) draw_panel(canvas, layouts[i], figs[i], opt, texts);
  if (zoom != nullptr) draw_zoom_box(canvas, layouts[0], *zoom, Style(opt));
  Drawn d;
  d.bgr = canvas.to_bgr();
  draw_texts(d.bgr, texts);
  return d;
}

}  // namespace

Drawn draw_trajectory_panels(const std::vector<TrajectoryFigure>& panels, const FigureOptions& opt) {
  const std::string error = check_panels(panels, opt);
  if (!error.empty()) return {{}, error};
  const std::vector<TrajectoryLayout> layouts = trajectory_panels_layout(panels, opt);
  int height = 0;
  for (const TrajectoryLayout& l : layouts) height = std::max(height, l.height_px);
  return draw_on_canvas(panels, layouts, height, opt, nullptr);
}

Drawn draw_trajectory(const TrajectoryFigure& fig, const FigureOptions& opt) {
  const TrajectoryZoom zoom = trajectory_zoom_layout(fig, opt);
  if (!zoom.window.shown) return draw_trajectory_panels({fig}, opt);
  const std::string error = check_panels({fig}, opt);
  if (!error.empty()) return {{}, error};
  const std::vector<TrajectoryFigure> figs{fig, zoom_figure(fig, zoom.window, Style(opt))};
  const std::vector<TrajectoryLayout> layouts{trajectory_overview_layout(fig, opt), zoom.panel};
  return draw_on_canvas(figs, layouts, zoom.panel.height_px, opt, &zoom.window);
}

}  // namespace hallway::render
