// The zoom panel of a trajectory figure: what a reader needs to tell estimates apart when they
// lie on top of each other. Localizers that agree to a centimetre on a 70 m route cannot be
// separated at any overview scale (at 20 px/m a centimetre is a fifth of a pixel), so only the
// last line drawn shows. Two designs were weighed. Small multiples (one panel per variant) prove
// that each variant was drawn, but at the overview's scale every panel looks the same and the
// reader still cannot compare them. A zoom on the stretch where they differ most puts them side
// by side, with the reference, at a scale where their differences are many pixels: it answers
// "do they differ, where, by how much, and which is nearer the truth" in one look. So the zoom:
// chosen from the data (the spread between the estimates), one panel under the overview at full
// width (a corridor's route is wide and flat, so beside it there is no room), and a box on the
// overview marking where it is.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/map_image.h"
#include "render/trajectory_parts.h"

namespace hallway::render {

namespace {

// Estimates closer than this many line widths at the overview's scale read as one line.
constexpr double kOverlapLineWidths = 3.0;
// The window is this many spreads high (the estimates' ±spread band is a quarter of it), and at
// least kMinZoomHeightM, so that agreement to a millimetre still shows some corridor around it.
constexpr double kHeightPerSpread = 8.0;
constexpr double kMinZoomHeightM = 0.1;
// A zoom that magnifies less than this adds nothing the overview does not show.
constexpr double kMinMagnification = 2.0;

struct Compared {
  std::vector<const Polyline*> lines;
  std::size_t n = 0;  // poses common to all of them
  double width_px = 0.0;
};

Compared compared_lines(const TrajectoryFigure& fig) {
  std::vector<int> ids = fig.compare_lines;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  Compared c;
  c.n = std::numeric_limits<std::size_t>::max();
  for (const int id : ids) {
    if (id < 0 || std::size_t(id) >= fig.lines.size()) continue;
    const Polyline& line = fig.lines[std::size_t(id)];
    c.lines.push_back(&line);
    c.n = std::min(c.n, line.points_m.size());
    c.width_px = std::max(c.width_px, std::clamp(double(line.width_px), 0.5, 20.0));
  }
  if (c.lines.size() < 2) c = Compared{};
  return c;
}

bool usable(const std::array<double, 2>& p) { return std::abs(p[0]) <= 1e9 && std::abs(p[1]) <= 1e9; }

struct PoseSpread {
  std::array<double, 2> mean{NAN, NAN};
  double spread_m = NAN;  // the largest distance of an estimate from the mean; NaN below two
};

PoseSpread spread_at(const Compared& c, std::size_t i) {
  PoseSpread s;
  double sx = 0.0, sy = 0.0;
  int k = 0;
  for (const Polyline* l : c.lines) {
    const auto& p = l->points_m[i];
    if (usable(p)) sx += p[0], sy += p[1], ++k;
  }
  if (k < 2) return s;
  s.mean = {sx / k, sy / k};
  s.spread_m = 0.0;
  for (const Polyline* l : c.lines) {
    const auto& p = l->points_m[i];
    if (usable(p)) s.spread_m = std::max(s.spread_m, std::hypot(p[0] - s.mean[0], p[1] - s.mean[1]));
  }
  return s;
}

// The mean of the finite values of v over [i - half, i + half], NaN where there are none.
std::vector<double> running_mean(const std::vector<PoseSpread>& v, std::size_t half) {
  std::vector<double> sum(v.size() + 1, 0.0), count(v.size() + 1, 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const bool ok = std::isfinite(v[i].spread_m);
    sum[i + 1] = sum[i] + (ok ? v[i].spread_m : 0.0);
    count[i + 1] = count[i] + (ok ? 1.0 : 0.0);
  }
  std::vector<double> out(v.size(), NAN);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t lo = i > half ? i - half : 0, hi = std::min(v.size(), i + half + 1);
    const double k = count[hi] - count[lo];
    if (k > 0.0 && std::isfinite(v[i].spread_m)) out[i] = (sum[hi] - sum[lo]) / k;
  }
  return out;
}

double median_spread_m(const std::vector<PoseSpread>& s) {
  std::vector<double> v;
  for (const PoseSpread& p : s)
    if (std::isfinite(p.spread_m)) v.push_back(p.spread_m);
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

bool inside(const ViewBox& b, const std::array<double, 2>& p) {
  return p[0] >= b.x0_m && p[0] <= b.x1_m && p[1] >= b.y0_m && p[1] <= b.y1_m;
}

// The first largest value: ties go to the earliest pose, so the choice is reproducible.
std::size_t peak_of(const std::vector<double>& v) {
  std::size_t best = v.size();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i]) && (best == v.size() || v[i] > v[best])) best = i;
  }
  return best;
}

std::string spread_text(double spread_m) {
  char buf[48];
  if (spread_m < 1.0) std::snprintf(buf, sizeof buf, "%.1f cm", 100.0 * spread_m);
  if (spread_m >= 1.0) std::snprintf(buf, sizeof buf, "%.2f m", spread_m);
  return buf;
}

// The route's direction at the peak: from the estimates' mean `half` poses before it to the mean
// `half` poses after (at least one each way; further out where the robot stood still). 0 when
// the route does not move at all.
double route_heading(const std::vector<PoseSpread>& s, std::size_t peak, std::size_t half) {
  const auto finite = [&](std::size_t i) { return std::isfinite(s[i].mean[0]) && std::isfinite(s[i].mean[1]); };
  for (std::size_t k = std::max<std::size_t>(half, 1); k < s.size(); k *= 2) {
    std::size_t a = peak > k ? peak - k : 0, b = std::min(s.size() - 1, peak + k);
    while (a < peak && !finite(a)) ++a;
    while (b > peak && !finite(b)) --b;
    const double dx = s[b].mean[0] - s[a].mean[0], dy = s[b].mean[1] - s[a].mean[1];
    if (finite(a) && finite(b) && std::hypot(dx, dy) > 1e-9) return std::atan2(dy, dx);
  }
  return 0.0;
}

}  // namespace

std::array<double, 2> ZoomWindow::to_zoom(double x_m, double y_m) const {
  const double dx = x_m - origin_m[0], dy = y_m - origin_m[1], c = std::cos(heading_rad), s = std::sin(heading_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

std::array<double, 2> ZoomWindow::to_map(double along_m, double across_m) const {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  return {origin_m[0] + c * along_m - s * across_m, origin_m[1] + s * along_m + c * across_m};
}

ZoomWindow choose_zoom_window(const TrajectoryFigure& fig, const TrajectoryLayout& overview) {
  ZoomWindow w;
  const Compared c = compared_lines(fig);
  if (c.n == 0) return w;
  std::vector<PoseSpread> s(c.n);
  for (std::size_t i = 0; i < c.n; ++i) s[i] = spread_at(c, i);
  const std::size_t half = std::min<std::size_t>(c.n / 200, 12);
  const std::vector<double> mean = running_mean(s, half);
  const std::size_t peak = peak_of(mean);
  if (peak == mean.size() || !(mean[peak] > 1e-9)) return w;  // identical: nothing to tell apart
  w.peak = peak;
  w.spread_m = mean[peak];
  w.spread_px = w.spread_m * overview.px_per_m;
  // Overlap is judged on the median, not the peak: a route that is one line but for one visible
  // excursion still hides every estimate under the last drawn nearly everywhere.
  w.shown = median_spread_m(s) * overview.px_per_m < kOverlapLineWidths * c.width_px;
  const double h = std::max(kMinZoomHeightM, kHeightPerSpread * w.spread_m), half_w = kZoomAspect * h / 2;
  w.origin_m = s[peak].mean;
  w.heading_rad = route_heading(s, peak, half);
  w.view = {-half_w, -h / 2, half_w, h / 2};
  const auto in_window = [&](std::size_t i) { return inside(w.view, w.to_zoom(s[i].mean[0], s[i].mean[1])); };
  w.first = w.last = peak;
  while (w.first > 0 && in_window(w.first - 1)) --w.first;
  while (w.last + 1 < c.n && in_window(w.last + 1)) ++w.last;
  return w;
}

// The map resampled in the zoom's frame (nearest cell), over the window and one cell around, at
// the map's resolution, or coarser when that would take more than kMaxZoomCells: the zoom draws
// at up to thousands of pixels per metre, where the whole map would be drawn unpooled (300 MB for
// a 10^8-cell map). Cells outside the map are unknown.
constexpr double kMaxZoomCells = 4e6;
GridLayer zoom_map(const GridLayer& map, const ZoomWindow& w) {
  GridLayer out;
  out.resolution_m = map.resolution_m;
  if (!has_map(map) || !check_map(map).empty()) return out;  // a broken map is reported by the overview
  const ViewBox& v = w.view;
  double res = map.resolution_m;
  const double area = (v.x1_m - v.x0_m + 2 * res) * (v.y1_m - v.y0_m + 2 * res);
  if (area / (res * res) > kMaxZoomCells) res = std::sqrt(area / kMaxZoomCells);
  out.resolution_m = res;
  out.origin_x_m = v.x0_m - res;
  out.origin_y_m = v.y0_m - res;
  out.width = int(std::ceil((v.x1_m - v.x0_m) / res)) + 2;
  out.height = int(std::ceil((v.y1_m - v.y0_m) / res)) + 2;
  out.cells.assign(std::size_t(out.width) * std::size_t(out.height), 255);
  for (int r = 0; r < out.height; ++r)
    for (int c = 0; c < out.width; ++c) {
      const auto m = w.to_map(out.origin_x_m + (c + 0.5) * res, out.origin_y_m + (r + 0.5) * res);
      const double fc = std::floor((m[0] - map.origin_x_m) / map.resolution_m);
      const double fr = std::floor((m[1] - map.origin_y_m) / map.resolution_m);
      if (fc >= 0 && fr >= 0 && fc < map.width && fr < map.height)
        out.cells[std::size_t(r) * std::size_t(out.width) + std::size_t(c)] =
            map.cells[std::size_t(fr) * std::size_t(map.width) + std::size_t(fc)];
    }
  return out;
}

// Points in the zoom's frame (non-finite ones stay so: they break the line there too).
std::vector<std::array<double, 2>> in_zoom_frame(const std::vector<std::array<double, 2>>& points,
                                                 const ZoomWindow& w) {
  std::vector<std::array<double, 2>> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(usable(p) ? w.to_zoom(p[0], p[1]) : p);
  return out;
}

// Each line's offset along the route from the reference line at the peak (positive: ahead), as the
// label of its dot: "v1: +1.2 cm along the route"; the reference's "v0 (the offsets' reference)".
// Without a reference line sampled like the compared ones, or with it outside the window, the
// lines' names alone (empty for the reference).
std::string dot_label(const TrajectoryFigure& fig, const ZoomWindow& w, std::size_t n, const Polyline& line) {
  const int ref = fig.reference_line;
  if (ref < 0 || std::size_t(ref) >= fig.lines.size()) return "";
  const Polyline& reference = fig.lines[std::size_t(ref)];
  if (reference.points_m.size() != n || !usable(reference.points_m[w.peak])) return "";
  // A reference outside the window (a kidnap's jump at the peak) gives offsets of metres that say
  // nothing about the estimates' agreement: no offsets then.
  const auto r = w.to_zoom(reference.points_m[w.peak][0], reference.points_m[w.peak][1]);
  if (!inside(w.view, r)) return &line == &reference ? "" : line.label;
  if (&line == &reference) return line.label + " (the offsets' reference)";
  const double along = w.to_zoom(line.points_m[w.peak][0], line.points_m[w.peak][1])[0] - r[0];
  char buf[32];
  std::snprintf(buf, sizeof buf, ": %+.1f cm along the route", 100.0 * along);
  return line.label + buf;
}

// Where each line is at the peak pose, as a dot in its colour. In a corridor the estimates differ
// mostly along the route (one is a centimetre ahead of another), which no amount of zoom turns
// into separate lines; dots at one instant show that difference as distance. Each dot is 1.5 px
// smaller than the one before, all rims go first, so dots at the same place nest as rings and
// every colour still shows.
void add_instant_dots(TrajectoryFigure& z, const TrajectoryFigure& fig, std::size_t n, const ZoomWindow& window,
                      const Style& style) {
  const std::size_t peak = window.peak;
  std::vector<const Polyline*> dotted;
  for (const Polyline& line : fig.lines)
    if (line.points_m.size() == n && usable(line.points_m[peak])) dotted.push_back(&line);
  const double step = 1.5, smallest = std::max(2.5, 0.25 * style.font);
  const double largest = std::max(0.4 * style.font, smallest + step * (double(dotted.size()) - 1));
  for (std::size_t k = 0; k < dotted.size(); ++k) {
    const float r = float(largest - step * double(k));
    z.points.push_back({"", style.marker_outline, in_zoom_frame({dotted[k]->points_m[peak]}, window), r + 1.0f});
  }
  for (std::size_t k = 0; k < dotted.size(); ++k) {
    const float r = float(largest - step * double(k));
    z.points.push_back({dot_label(fig, window, n, *dotted[k]), dotted[k]->color,
                        in_zoom_frame({dotted[k]->points_m[peak]}, window), r});
  }
}

TrajectoryFigure zoom_figure(const TrajectoryFigure& fig, const ZoomWindow& window, const Style& style) {
  TrajectoryFigure z;
  const std::size_t n = compared_lines(fig).n;
  z.title = "zoom on the box, turned with the route: estimates within " + spread_text(window.spread_m) +
            " of their mean (dots: pose " + std::to_string(window.peak) + ")";
  z.map = zoom_map(fig.map, window);
  z.view = window.view;
  z.start_end_markers = false;
  z.x_title = "along the route [m]";
  z.y_title = "across [m]";
  // Lines sampled like the compared ones are cut to the route through the window (one pose more
  // on each side, so that they reach its edges): other passes of the same corridor would cross the
  // window too and could not be told from this one.
  const std::size_t lo = window.first > 0 ? window.first - 1 : 0, hi = std::min(n, window.last + 2);
  for (const Polyline& line : fig.lines) {
    Polyline cut = line;
    cut.label.clear();
    if (line.points_m.size() == n && lo < hi) {
      cut.points_m.assign(line.points_m.begin() + long(lo), line.points_m.begin() + long(hi));
    }
    cut.points_m = in_zoom_frame(cut.points_m, window);
    z.lines.push_back(cut);
  }
  for (const PointSet& p : fig.points)
    z.points.push_back({"", p.color, in_zoom_frame(p.points_m, window), p.radius_px});
  if (lo < hi) add_instant_dots(z, fig, n, window, style);
  return z;
}

TrajectoryZoom trajectory_zoom_layout(const TrajectoryFigure& fig, const FigureOptions& opt) {
  TrajectoryZoom z;
  const TrajectoryLayout overview = trajectory_overview_layout(fig, opt);
  z.window = choose_zoom_window(fig, overview);
  if (!z.window.shown) return z;
  const int w = std::clamp(opt.width_px, kMinWidthPx, kMaxWidthPx);
  const Style style(opt);
  z.panel = layout_trajectory_panel(zoom_figure(fig, z.window, style), style, 0, w, 0, overview.height_px);
  z.window.magnification = z.panel.px_per_m / overview.px_per_m;
  if (z.window.magnification < kMinMagnification) {
    z.window.shown = false;
    z.panel = TrajectoryLayout{};
  }
  return z;
}

}  // namespace hallway::render
