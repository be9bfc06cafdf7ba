// Tests of the trajectory figure's reading aids: reference dots under the estimates, a legend
// swatch for every point set, and the zoom panel where overlapping estimates differ most.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "render/figures.h"
#include "render/trajectory_parts.h"
#include "render_support.h"

using namespace hallway::render;
using namespace render_test;

namespace {

constexpr Color kMagenta{255, 70, 255};
constexpr Color kDark{20, 20, 20};  // the zoom box and the dots' rims (Style::marker_outline)

// Three estimates along a 40 m corridor at y = 2, sampled at the same 401 instants, a millimetre
// apart except around x = 25 m, where they part by up to 2 cm across the corridor: far below a
// pixel at the overview's 37 px/m, so they overlap there.
TrajectoryFigure overlapping_estimates() {
  TrajectoryFigure fig;
  fig.title = "corridor";
  fig.map = room_map(40.0, 4.0, 0.05, 2, 0);
  const Color colors[] = {kRed, kBlue, kGreen};
  for (int k = 0; k < 3; ++k) {
    Polyline line{"v" + std::to_string(k), colors[k], {}, 1.8f};
    for (int i = 0; i <= 400; ++i) {
      const double x = 2.0 + 0.09 * i, bump = std::exp(-std::pow((x - 25.0) / 0.5, 2));
      line.points_m.push_back({x, 2.0 + (k - 1) * (0.001 + 0.02 * bump)});
    }
    fig.lines.push_back(line);
    fig.compare_lines.push_back(k);
  }
  return fig;
}

// Whether some pixel of column x within rows [y0, y1) has colour c.
bool column_has(const cv::Mat& img, int x, int y0, int y1, Color c, int tol) {
  for (int y = y0; y < y1; ++y)
    if (near_color(img.at<cv::Vec3b>(y, x), c, tol)) return true;
  return false;
}

int pixels_near(const cv::Mat& img, const PixelRect& r, Color c, int tol) {
  int n = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) n += near_color(img.at<cv::Vec3b>(y, x), c, tol) ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("an estimate line stays visible on top of a keyframe dot where they cross") {
  const TempDir dir("render");
  TrajectoryFigure fig;
  fig.map = room_map(40.0, 30.0, 0.1, 5, 0);
  fig.lines.push_back({"csm", kBlue, {{5.0, 10.0}, {35.0, 10.0}}, 2.0f});
  fig.points.push_back({"held-out keyframes", kRed, {{20.0, 10.0}}, 8.0f});
  const FigureOptions opt;
  const std::string path = dir.file("cross.png");
  REQUIRE(write_trajectory_png(fig, opt, path).ok);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  const TrajectoryLayout l = trajectory_layout(fig, opt);
  const auto centre = l.to_pixel(20.0, 10.0);
  CHECK(near_color(pixel_at(img, centre), kBlue, 40));                       // the line, on top
  CHECK(near_color(pixel_at(img, {centre[0], centre[1] - 5.0}), kRed, 40));  // the dot, beside it
  CHECK(near_color(pixel_at(img, {centre[0], centre[1] + 5.0}), kRed, 40));
}

TEST_CASE("the legend has an entry for map keyframes whose swatch shows its colour") {
  const TempDir dir("render");
  TrajectoryFigure fig;
  fig.map = room_map(40.0, 30.0, 0.1, 5, 0);
  fig.lines.push_back({"csm", kBlue, {{5.0, 10.0}, {35.0, 10.0}}, 1.8f});
  fig.points.push_back({"map keyframes", kMagenta, {{10.0, 10.0}, {30.0, 20.0}}, 2.0f});
  fig.points.push_back({"held-out keyframes", kRed, {{20.0, 10.0}}, 2.5f});
  const FigureOptions opt;
  const std::string path = dir.file("legend.png");
  REQUIRE(write_trajectory_png(fig, opt, path).ok);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  const TrajectoryLayout l = trajectory_layout(fig, opt);
  const LegendItem* map_keyframes = nullptr;
  for (const LegendItem& item : l.legend)
    if (item.label == "map keyframes") map_keyframes = &item;
  REQUIRE(map_keyframes != nullptr);
  const PixelRect& s = map_keyframes->swatch;
  CHECK(s.x >= l.bands.legend.x);
  CHECK(s.y >= l.bands.legend.y);
  CHECK(s.y + s.h <= l.bands.legend.y + l.bands.legend.h);
  // Three dots of radius 2: a few fully coloured pixels each.
  CHECK(pixels_near(img, s, kMagenta, 40) >= 6);
  CHECK(pixels_near(img, s, kRed, 40) == 0);
  // The dots in the plot have the same colour.
  CHECK(near_color(pixel_at(img, l.to_pixel(30.0, 20.0)), kMagenta, 40));
}

TEST_CASE("overlapping estimates get a zoom panel below the overview that shows each colour") {
  const TempDir dir("render");
  TrajectoryFigure fig = overlapping_estimates();
  // One occupied cell, [25.10, 25.15) x [2.05, 2.10) m, inside the zoom's window.
  fig.map.cells[size_t(41) * size_t(fig.map.width) + 502] = 100;
  const FigureOptions opt;
  const TrajectoryZoom zoom = trajectory_zoom_layout(fig, opt);
  REQUIRE(zoom.window.shown);
  CHECK(zoom.window.magnification > 10.0);
  const TrajectoryLayout overview = trajectory_layout(fig, opt);
  CHECK(zoom.panel.bands.panel.y >= overview.bands.x_title.y + overview.bands.x_title.h);
  CHECK(overview.height_px == zoom.panel.height_px);
  const std::string path = dir.file("zoom.png");
  REQUIRE(write_trajectory_png(fig, opt, path).ok);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  REQUIRE(img.rows == zoom.panel.height_px);
  // In the overview the line drawn last hides the others; in the zoom each shows at x = 25 m.
  const PixelRect& o = overview.bands.plot;
  const int ox = int(overview.to_pixel(25.0, 2.0)[0]);
  CHECK_FALSE(column_has(img, ox, o.y, o.y + o.h, kRed, 30));
  const PixelRect& z = zoom.panel.bands.plot;
  // The zoom is drawn in the route's frame (the route runs along +x here).
  const auto zoomed = [&](double x, double y) {
    const auto p = zoom.window.to_zoom(x, y);
    return zoom.panel.to_pixel(p[0], p[1]);
  };
  const int zx = int(zoomed(25.0, 2.0)[0]);
  for (const Color c : {kRed, kBlue, kGreen}) CHECK(column_has(img, zx, z.y, z.y + z.h, c, 30));
  // The zoom draws the map where it is: the cell, and free space beside it.
  CHECK(near_color(pixel_at(img, zoomed(25.125, 2.075)), opt.map_occupied, 2));
  CHECK(near_color(pixel_at(img, zoomed(25.0, 2.075)), opt.map_free, 2));
  // The box on the overview marks the window.
  const auto at = overview.to_pixel(25.0, 2.0);
  const PixelRect around{int(at[0]) - 20, int(at[1]) - 20, 40, 40};
  CHECK(pixels_near(img, around, kDark, 30) > 10);
}

TEST_CASE("the zoom window is chosen where the estimates differ most") {
  const TrajectoryFigure fig = overlapping_estimates();
  const ZoomWindow w = trajectory_zoom_layout(fig, FigureOptions{}).window;
  REQUIRE(w.shown);
  const auto& peak = fig.lines[0].points_m[w.peak];
  CHECK(std::abs(peak[0] - 25.0) < 0.3);
  CHECK(w.spread_m == Approx(0.02).margin(0.004));
  CHECK(w.heading_rad == Approx(0.0).margin(1e-6));  // the route runs along +x
  const auto at = w.to_zoom(25.0, 2.0);
  CHECK(w.view.x0_m < at[0]);
  CHECK(w.view.x1_m > at[0]);
  CHECK(w.view.y0_m < at[1] - 0.02);
  CHECK(w.view.y1_m > at[1] + 0.02);
  CHECK((w.view.x1_m - w.view.x0_m) == Approx(kZoomAspect * (w.view.y1_m - w.view.y0_m)));
  CHECK(w.first < w.peak);
  CHECK(w.last > w.peak);
  // Moving the bump moves the window.
  TrajectoryFigure moved = fig;
  for (Polyline& line : moved.lines)
    for (auto& p : line.points_m) p = {42.0 - p[0], p[1]};
  const ZoomWindow m = trajectory_zoom_layout(moved, FigureOptions{}).window;
  CHECK(std::abs(moved.lines[0].points_m[m.peak][0] - 17.0) < 0.3);
}

TEST_CASE("the zoom turns with the route and states each estimate's offset along it") {
  // The corridor of overlapping_estimates turned by 30 deg, one estimate 3 cm ahead of the
  // reference at every pose, the other 1 cm behind.
  const double a = 30.0 * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  TrajectoryFigure fig;
  fig.title = "diagonal corridor";
  const Color colors[] = {kRed, kBlue, kGreen};
  const double ahead[] = {0.0, 0.03, -0.01};
  for (int k = 0; k < 3; ++k) {
    Polyline line{"v" + std::to_string(k), colors[k], {}, 1.8f};
    for (int i = 0; i <= 400; ++i) {
      const double along = 0.09 * i + ahead[k], across = (k - 1) * 0.002;
      line.points_m.push_back({10.0 + c * along - s * across, 5.0 + s * along + c * across});
    }
    fig.lines.push_back(line);
  }
  fig.compare_lines = {1, 2};
  fig.reference_line = 0;
  const FigureOptions opt;
  const TrajectoryZoom zoom = trajectory_zoom_layout(fig, opt);
  REQUIRE(zoom.window.shown);
  CHECK(zoom.window.heading_rad == Approx(a).margin(1e-3));
  // In the zoom frame the estimates lie along x: their across-route offsets are millimetres.
  const auto p1 =
      zoom.window.to_zoom(fig.lines[1].points_m[zoom.window.peak][0], fig.lines[1].points_m[zoom.window.peak][1]);
  const auto p2 =
      zoom.window.to_zoom(fig.lines[2].points_m[zoom.window.peak][0], fig.lines[2].points_m[zoom.window.peak][1]);
  CHECK(p1[0] - p2[0] == Approx(0.04).margin(1e-6));
  CHECK(std::abs(p1[1] - p2[1]) == Approx(0.002).margin(1e-6));
  const auto back = zoom.window.to_map(p1[0], p1[1]);
  CHECK(back[0] == Approx(fig.lines[1].points_m[zoom.window.peak][0]));
  CHECK(back[1] == Approx(fig.lines[1].points_m[zoom.window.peak][1]));
  const TrajectoryFigure z = zoom_figure(fig, zoom.window, Style(opt));
  CHECK(z.x_title == "along the route [m]");
  std::vector<std::string> labels;
  for (const PointSet& p : z.points)
    if (!p.label.empty()) labels.push_back(p.label);
  CHECK(labels == std::vector<std::string>{"v0 (the offsets' reference)", "v1: +3.0 cm along the route",
                                           "v2: -1.0 cm along the route"});
  const TempDir dir("render");
  REQUIRE(write_trajectory_png(fig, opt, dir.file("diagonal.png")).ok);
  // A reference outside the window (a kidnap's jump) gives no offsets, only the names.
  for (auto& p : fig.lines[0].points_m) p[1] += 5.0;
  const TrajectoryZoom away = trajectory_zoom_layout(fig, opt);
  REQUIRE(away.window.shown);
  labels.clear();
  for (const PointSet& p : zoom_figure(fig, away.window, Style(opt)).points)
    if (!p.label.empty()) labels.push_back(p.label);
  CHECK(labels == std::vector<std::string>{"v1", "v2"});
}

TEST_CASE("estimates apart at the overview's scale, or not compared, get no zoom") {
  TrajectoryFigure apart = overlapping_estimates();
  for (auto& p : apart.lines[2].points_m) p[1] += 1.0;  // 37 px away from the others
  CHECK_FALSE(trajectory_zoom_layout(apart, FigureOptions{}).window.shown);
  TrajectoryFigure uncompared = overlapping_estimates();
  uncompared.compare_lines = {0, 7, -1};  // one valid line is nothing to compare
  CHECK_FALSE(trajectory_zoom_layout(uncompared, FigureOptions{}).window.shown);
  TrajectoryFigure identical = overlapping_estimates();
  identical.lines[1].points_m = identical.lines[2].points_m = identical.lines[0].points_m;
  CHECK_FALSE(trajectory_zoom_layout(identical, FigureOptions{}).window.shown);
  const TrajectoryLayout l = trajectory_layout(apart, FigureOptions{});
  CHECK(l.height_px == l.bands.panel.h);
}

TEST_CASE("a figure with a zoom gives byte-identical PNGs") {
  const TempDir dir("render");
  const TrajectoryFigure fig = overlapping_estimates();
  REQUIRE(write_trajectory_png(fig, FigureOptions{}, dir.file("a.png")).ok);
  REQUIRE(write_trajectory_png(fig, FigureOptions{}, dir.file("b.png")).ok);
  const std::string a = file_bytes(dir.file("a.png"));
  CHECK(a.size() > 1000);
  CHECK(a == file_bytes(dir.file("b.png")));
}
