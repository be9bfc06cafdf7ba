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

}  // namespace

ZoomWindow choose_zoom_window(const TrajectoryFigure& fig, const TrajectoryLayout& overview) {
  ZoomWindow w;
  const Compared c = compared_lines(fig);
  if (c.n == 0) return w;
  std::vector<PoseSpread> s(c.n);
  for (std::size_t i = 0; i < c.n; ++i) s[i] = spread_at(c, i);
  const std::vector<double> mean = running_mean(s, std::min<std::size_t>(c.n / 200, 12));
  const std::size_t peak = peak_of(mean);
  if (peak == mean.size() || !(mean[peak] > 1e-9)) return w;  // identical: nothing to tell apart
  w.peak = peak;
  w.spread_m = mean[peak];
  w.spread_px = w.spread_m * overview.px_per_m;
  // Overlap is judged on the median, not the peak: a route that is one line but for one visible
  // excursion still hides every estimate under the last drawn nearly everywhere.
  w.shown = median_spread_m(s) * overview.px_per_m < kOverlapLineWidths * c.width_px;
  const double h = std::max(kMinZoomHeightM, kHeightPerSpread * w.spread_m), half_w = kZoomAspect * h / 2;
  const auto& m = s[peak].mean;
  w.view = {m[0] - half_w, m[1] - h / 2, m[0] + half_w, m[1] + h / 2};
  w.first = w.last = peak;
  while (w.first > 0 && inside(w.view, s[w.first - 1].mean)) --w.first;
  while (w.last + 1 < c.n && inside(w.view, s[w.last + 1].mean)) ++w.last;
  return w;
}

// The cells of `map` under `v` and one more around: the zoom draws at up to thousands of pixels per
// metre, where the whole map would be drawn unpooled (300 MB for a 10^8-cell map).
GridLayer cropped_map(const GridLayer& map, const ViewBox& v) {
  GridLayer out;
  out.resolution_m = map.resolution_m;
  if (!has_map(map) || !check_map(map).empty()) return out;  // a broken map is reported by the overview
  auto cell = [&](double m, double origin, int size) {
    return int(std::clamp(std::floor((m - origin) / map.resolution_m), -1.0, double(size)));
  };
  const int c0 = std::max(0, cell(v.x0_m, map.origin_x_m, map.width) - 1);
  const int c1 = std::min(map.width - 1, cell(v.x1_m, map.origin_x_m, map.width) + 1);
  const int r0 = std::max(0, cell(v.y0_m, map.origin_y_m, map.height) - 1);
  const int r1 = std::min(map.height - 1, cell(v.y1_m, map.origin_y_m, map.height) + 1);
  if (c0 > c1 || r0 > r1) return out;
  out.width = c1 - c0 + 1, out.height = r1 - r0 + 1;
  out.origin_x_m = map.origin_x_m + c0 * map.resolution_m;
  out.origin_y_m = map.origin_y_m + r0 * map.resolution_m;
  for (int r = r0; r <= r1; ++r) {
    const auto row = map.cells.begin() + long(r) * map.width;
    out.cells.insert(out.cells.end(), row + c0, row + c1 + 1);
  }
  return out;
}

// Where each line is at the peak pose, as a dot in its colour. In a corridor the estimates differ
// mostly along the route (one is a centimetre ahead of another), which no amount of zoom turns
// into separate lines; dots at one instant show that difference as distance. Each dot is 1.5 px
// smaller than the one before, all rims go first, so dots at the same place nest as rings and
// every colour still shows.
void add_instant_dots(TrajectoryFigure& z, const TrajectoryFigure& fig, std::size_t n, std::size_t peak,
                      const Style& style) {
  std::vector<const Polyline*> dotted;
  for (const Polyline& line : fig.lines)
    if (line.points_m.size() == n && usable(line.points_m[peak])) dotted.push_back(&line);
  const double step = 1.5, smallest = std::max(2.5, 0.25 * style.font);
  const double largest = std::max(0.4 * style.font, smallest + step * (double(dotted.size()) - 1));
  for (std::size_t k = 0; k < dotted.size(); ++k) {
    const float r = float(largest - step * double(k));
    z.points.push_back({"", style.marker_outline, {dotted[k]->points_m[peak]}, r + 1.0f});
  }
  for (std::size_t k = 0; k < dotted.size(); ++k) {
    const float r = float(largest - step * double(k));
    z.points.push_back({"", dotted[k]->color, {dotted[k]->points_m[peak]}, r});
  }
}

TrajectoryFigure zoom_figure(const TrajectoryFigure& fig, const ZoomWindow& window, const Style& style) {
  TrajectoryFigure z;
  z.title = "zoom on the box above: estimates up to " + spread_text(window.spread_m) + " from their mean (dots: pose " +
            std::to_string(window.peak) + ")";
  z.map = cropped_map(fig.map, window.view);
  z.view = window.view;
  z.start_end_markers = false;
  // Lines sampled like the compared ones are cut to the route through the window (one pose more
  // on each side, so that they reach its edges): other passes of the same corridor would cross the
  // window too and could not be told from this one.
  const std::size_t n = compared_lines(fig).n;
  const std::size_t lo = window.first > 0 ? window.first - 1 : 0, hi = std::min(n, window.last + 2);
  for (const Polyline& line : fig.lines) {
    Polyline cut = line;
    cut.label.clear();
    if (line.points_m.size() == n && lo < hi) {
      cut.points_m.assign(line.points_m.begin() + long(lo), line.points_m.begin() + long(hi));
    }
    z.lines.push_back(cut);
  }
  for (const PointSet& p : fig.points) z.points.push_back({"", p.color, p.points_m, p.radius_px});
  if (lo < hi) add_instant_dots(z, fig, n, window.peak, style);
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
