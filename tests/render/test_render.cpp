// Tests of the render library: pixels land where the published layouts say, and output is
// deterministic and honest about failures.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "render/figures.h"
#include "render/ticks.h"
#include "render_support.h"

namespace fs = std::filesystem;
using namespace hallway::render;
using namespace render_test;

namespace {

TrajectoryFigure office_figure() {
  TrajectoryFigure fig;
  fig.title = "office";
  fig.map = room_map(40.0, 30.0, 0.1, 5, 20);
  Polyline line{"csm", kRed, {{5.0, 10.0}, {20.0, 10.0}, {35.0, 10.0}}, 5.0f};
  fig.lines.push_back(line);
  fig.lines.push_back({"odometry", kBlue, {{5.0, 20.0}, {20.0, 22.0}, {35.0, 20.0}}, 2.0f});
  return fig;
}

}  // namespace

TEST_CASE("nice tick steps are 1, 2 or 5 times a power of ten") {
  CHECK(nice_step_at_least(0.3) == Approx(0.5));
  CHECK(nice_step_at_least(7.0) == Approx(10.0));
  CHECK(nice_step_at_least(2.0) == Approx(2.0));
  CHECK(nice_step_at_most(0.3) == Approx(0.2));
  CHECK(nice_step_at_most(14.0) == Approx(10.0));
  CHECK(tick_values(-0.1, 1.05, 0.5) == std::vector<double>{0.0, 0.5, 1.0});
  CHECK(format_tick(-0.0001, 2) == "0.00");
  CHECK(format_tick(2.5, decimals_for_step(0.5)) == "2.5");
}

TEST_CASE("trajectory pixels have the series, map and background colours at layout positions") {
  const TempDir dir("render");
  const TrajectoryFigure fig = office_figure();
  const FigureOptions opt;
  const std::string path = dir.file("office.png");
  const RenderResult r = write_trajectory_png(fig, opt, path);
  REQUIRE(r.ok);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  const TrajectoryLayout l = trajectory_layout(fig, opt);
  REQUIRE(img.cols == opt.width_px);
  REQUIRE(img.rows == l.height_px);
  CHECK(r.width_px == img.cols);
  CHECK(r.height_px == img.rows);
  CHECK(r.elapsed_ms > 0.0);

  CHECK(near_color(pixel_at(img, l.to_pixel(12.0, 10.0)), kRed));
  CHECK(near_color(pixel_at(img, l.to_pixel(27.0, 10.0)), kRed));
  CHECK(near_color(pixel_at(img, l.to_pixel(0.25, 15.0)), opt.map_occupied, 2));  // left wall
  CHECK(near_color(pixel_at(img, l.to_pixel(20.0, 5.0)), opt.map_free, 2));
  CHECK(near_color(pixel_at(img, l.to_pixel(20.0, 29.5)), opt.map_unknown, 2));
  CHECK(near_color(img.at<cv::Vec3b>(img.rows - 1, 0), opt.background, 0));
  // The whole map is visible, at equal scale.
  CHECK(l.min_x_m <= 0.0);
  CHECK(l.max_x_m >= 40.0);
  CHECK(l.min_y_m <= 0.0);
  CHECK(l.max_y_m >= 30.0);
  CHECK((l.max_x_m - l.min_x_m) * l.px_per_m == Approx(l.bands.plot.w));
  CHECK((l.max_y_m - l.min_y_m) * l.px_per_m == Approx(l.bands.plot.h));
}

TEST_CASE("a 70 m x 2 m corridor is letterboxed, keeps equal scale and shows its axes") {
  const TempDir dir("render");
  TrajectoryFigure fig;
  fig.map = room_map(70.0, 2.0, 0.05, 2, 0);
  fig.lines.push_back({"ground truth", kGreen, {{1.0, 1.0}, {69.0, 1.0}}, 3.0f});
  FigureOptions opt;
  const TrajectoryLayout l = trajectory_layout(fig, opt);
  CHECK(l.max_y_m - l.min_y_m > 2.0 * 3);  // letterboxed well beyond the corridor's 2 m
  CHECK(l.bands.plot.h >= 8 * opt.font_px);
  CHECK(l.min_x_m <= 0.0);
  CHECK(l.max_x_m >= 70.0);
  const std::string path = dir.file("corridor.png");
  REQUIRE(write_trajectory_png(fig, opt, path).ok);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  CHECK(img.cols == 1600);
  CHECK(near_color(pixel_at(img, l.to_pixel(35.0, 1.0)), kGreen));
  CHECK(non_background_pixels(img, l.bands.x_tick_labels, opt.background) > 50);
  CHECK(non_background_pixels(img, l.bands.y_tick_labels, opt.background) > 20);
}

TEST_CASE("panels share the width and each draws its own lines") {
  const TempDir dir("render");
  std::vector<TrajectoryFigure> panels(3, office_figure());
  panels[1].lines[0].color = kGreen;
  FigureOptions opt;
  opt.width_px = 1500;
  const std::string path = dir.file("panels.png");
  const RenderResult r = write_trajectory_panels_png(panels, opt, path);
  REQUIRE(r.ok);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  const std::vector<TrajectoryLayout> ls = trajectory_panels_layout(panels, opt);
  REQUIRE(ls.size() == 3);
  CHECK(img.cols == 1500);
  CHECK(ls[0].bands.panel.x + ls[0].bands.panel.w == ls[1].bands.panel.x);
  CHECK(ls[2].bands.panel.x + ls[2].bands.panel.w == 1500);
  CHECK(near_color(pixel_at(img, ls[1].to_pixel(12.0, 10.0)), kGreen));
  CHECK(near_color(pixel_at(img, ls[2].to_pixel(12.0, 10.0)), kRed));
  CHECK(non_background_pixels(img, ls[2].bands.title, opt.background) > 20);
}

TEST_CASE("a plot's known maximum reaches the row the layout predicts, labels are drawn") {
  const TempDir dir("render");
  PlotFigure fig;
  fig.title = "translation error";
  fig.x_label = "pose index";
  fig.y_label = "translation error [m]";
  Series s{"csm", kRed, {}, {}};
  for (int i = 0; i <= 100; ++i) {
    s.x.push_back(i);
    s.y.push_back(4.0 - std::abs(i - 50) * 0.06);  // peak 4.0 at x = 50
  }
  fig.series.push_back(s);
  const FigureOptions opt;
  const PlotLayout l = plot_layout(fig, opt);
  CHECK(l.min_y == 0.0);
  CHECK(l.max_y == Approx(4.0 * 1.05));
  const std::string path = dir.file("plot.png");
  REQUIRE(write_plot_png(fig, opt, path).ok);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  CHECK(img.cols == opt.width_px);
  CHECK(img.rows == l.height_px);
  const auto peak = l.to_pixel(50.0, 4.0);
  int top = -1;
  for (int y = l.bands.plot.y; y < l.bands.plot.y + l.bands.plot.h && top < 0; ++y) {
    if (near_color(img.at<cv::Vec3b>(y, int(peak[0])), kRed, 40)) top = y;
  }
  CHECK(std::abs(top - peak[1]) <= 2.5);
  CHECK(near_color(pixel_at(img, peak), kRed, 40));
  CHECK(non_background_pixels(img, l.bands.x_tick_labels, opt.background) > 50);
  CHECK(non_background_pixels(img, l.bands.y_tick_labels, opt.background) > 50);
  CHECK(non_background_pixels(img, l.bands.x_title, opt.background) > 30);
  CHECK(non_background_pixels(img, l.bands.y_title, opt.background) > 30);
  CHECK(non_background_pixels(img, l.bands.legend, opt.background) > 30);
}

TEST_CASE("plots survive empty series, single points, NaN and all-zero data") {
  const TempDir dir("render");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::vector<Series>> cases = {
      {},
      {{"empty", kRed, {}, {}}},
      {{"one", kRed, {3.0}, {2.0}}},
      {{"nan", kRed, {0, 1, 2, 3, 4}, {1.0, nan, 2.0, nan, 3.0}}},
      {{"all nan", kRed, {0, 1}, {nan, nan}}},
      {{"zero", kRed, {0, 1, 2}, {0.0, 0.0, 0.0}}},
      {{"negative", kBlue, {0, 1, 2}, {-1.0, 0.5, -3.0}}},
      {{"huge", kBlue, {0, 1, 2}, {1e300, -1e300, std::numeric_limits<double>::infinity()}}},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    PlotFigure fig;
    fig.series = cases[i];
    const RenderResult r = write_plot_png(fig, FigureOptions{}, dir.file(std::to_string(i) + ".png"));
    INFO("case " << i << ": " << r.error);
    CHECK(r.ok);
    const PlotLayout l = plot_layout(fig, FigureOptions{});
    CHECK(std::isfinite(l.min_y));
    CHECK(l.max_y > l.min_y);
  }
}

TEST_CASE("small multiples: a given y_max is the top of the axis, aspect the plot's height") {
  PlotFigure fig;
  fig.series.push_back({"csm", kRed, {0, 1, 2}, {0.01, 0.03, 0.02}});
  const FigureOptions opt;
  const PlotLayout own = plot_layout(fig, opt);
  CHECK(own.max_y == Approx(0.03 * 1.05));
  fig.y_max = 0.5;  // the largest of the other strips
  fig.aspect = 0.11;
  const PlotLayout shared = plot_layout(fig, opt);
  CHECK(shared.min_y == 0.0);
  CHECK(shared.max_y == 0.5);
  CHECK(shared.bands.plot.h == Approx(0.11 * shared.bands.plot.w).margin(1.0));
  CHECK(shared.bands.plot.h < own.bands.plot.h / 3);
  fig.y_max = -1.0;  // below the data's lower end: ignored
  CHECK(plot_layout(fig, opt).max_y == Approx(0.03 * 1.05));
  // Stacked, the strips' pixels add up.
  const TempDir dir("render");
  PlotFigure other = fig;
  other.y_max = 0.5;
  REQUIRE(write_plot_stack_png({other, other}, opt, dir.file("stack.png")).ok);
  CHECK(cv::imread(dir.file("stack.png"), cv::IMREAD_COLOR).rows == 2 * shared.height_px);
}

TEST_CASE("a single point of a plot is drawn as a dot") {
  const TempDir dir("render");
  PlotFigure fig;
  fig.series.push_back({"one", kRed, {3.0}, {2.0}});
  const FigureOptions opt;
  const std::string path = dir.file("dot.png");
  REQUIRE(write_plot_png(fig, opt, path).ok);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  CHECK(near_color(pixel_at(img, plot_layout(fig, opt).to_pixel(3.0, 2.0)), kRed, 40));
}

TEST_CASE("strip cells are coloured where flags are set") {
  const TempDir dir("render");
  StripFigure fig;
  fig.title = "long straight";
  fig.x_label = "pose index";
  std::vector<std::uint8_t> flags(20, 0);
  flags[7] = 1;
  fig.rows.push_back({"csm_linefit", kBlue, flags});
  fig.rows.push_back({"icp_ransac", kGreen, std::vector<std::uint8_t>(20, 1)});
  const FigureOptions opt;
  const StripLayout l = strip_layout(fig, opt);
  REQUIRE(l.rows.size() == 2);
  const std::string path = dir.file("strip.png");
  REQUIRE(write_strip_png(fig, opt, path).ok);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  CHECK(img.cols == opt.width_px);
  CHECK(img.rows == l.height_px);
  const double mid0 = l.rows[0].y + l.rows[0].h / 2.0, mid1 = l.rows[1].y + l.rows[1].h / 2.0;
  CHECK(near_color(pixel_at(img, {l.to_column(7), mid0}), kBlue, 2));
  CHECK(!near_color(pixel_at(img, {l.to_column(3), mid0}), kBlue, 60));
  CHECK(near_color(pixel_at(img, {l.to_column(3), mid1}), kGreen, 2));
  CHECK(non_background_pixels(img, l.bands.y_tick_labels, opt.background) > 50);
  CHECK(non_background_pixels(img, l.bands.x_tick_labels, opt.background) > 30);
}

TEST_CASE("the same input gives byte-identical PNGs") {
  const TempDir dir("render");
  const TrajectoryFigure fig = office_figure();
  REQUIRE(write_trajectory_png(fig, FigureOptions{}, dir.file("a.png")).ok);
  REQUIRE(write_trajectory_png(fig, FigureOptions{}, dir.file("b.png")).ok);
  const std::string a = file_bytes(dir.file("a.png"));
  CHECK(a.size() > 1000);
  CHECK(a == file_bytes(dir.file("b.png")));
  CHECK(a.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
}

TEST_CASE("failures come back in the result, naming the path") {
  const TempDir dir("render");
  const std::string bad = (dir.path() / "no_such_dir" / "fig.png").string();
  const RenderResult r = write_trajectory_png(office_figure(), FigureOptions{}, bad);
  CHECK_FALSE(r.ok);
  CHECK(r.error.find(bad) != std::string::npos);
  CHECK_FALSE(fs::exists(bad));

  FigureOptions narrow;
  narrow.width_px = 100;
  const RenderResult n = write_plot_png(PlotFigure{}, narrow, dir.file("narrow.png"));
  CHECK_FALSE(n.ok);
  CHECK(n.error.find("width_px") != std::string::npos);

  TrajectoryFigure broken = office_figure();
  broken.map.cells.pop_back();
  const RenderResult m = write_trajectory_png(broken, FigureOptions{}, dir.file("broken.png"));
  CHECK_FALSE(m.ok);
  CHECK(m.error.find("cells") != std::string::npos);

  CHECK_FALSE(write_trajectory_panels_png({}, FigureOptions{}, dir.file("none.png")).ok);
}

TEST_CASE("empty figures, zero-size maps and far-away points still render") {
  const TempDir dir("render");
  const TrajectoryFigure empty;
  CHECK(write_trajectory_png(empty, FigureOptions{}, dir.file("empty.png")).ok);
  CHECK(write_strip_png(StripFigure{}, FigureOptions{}, dir.file("strip.png")).ok);

  TrajectoryFigure far = office_figure();
  far.lines[1].points_m.push_back({1e7, -1e7});
  far.lines[1].points_m.push_back({std::nan(""), 3.0});
  far.points.push_back({"keyframes", kGreen, {{1e12, 5.0}, {10.0, 10.0}}, 4.0f});
  const TrajectoryLayout l = trajectory_layout(far, FigureOptions{});
  CHECK(l.max_x_m - l.min_x_m < 100.0);  // the map still fills the figure
  CHECK(write_trajectory_png(far, FigureOptions{}, dir.file("far.png")).ok);

  TrajectoryFigure no_map;
  no_map.lines.push_back({"alone", kRed, {{2.0, 2.0}}, 2.0f});
  FigureOptions small;
  small.width_px = 200;
  small.font_px = 4;  // clamped to 12
  const RenderResult r = write_trajectory_png(no_map, small, dir.file("small.png"));
  CHECK(r.ok);
  CHECK(r.width_px == 200);
}

TEST_CASE("a plot series whose x and y differ in length is refused, naming it, no file is written") {
  const TempDir dir("render");
  PlotFigure fig;
  fig.series.push_back(Series{"csm", kRed, {0.0, 1.0, 2.0}, {0.1, 0.2}});
  const std::string path = dir.file("bad.png");
  const RenderResult r = write_plot_png(fig, FigureOptions{}, path);
  CHECK_FALSE(r.ok);
  CHECK(r.error.find("plot series 'csm': 3 x values for 2 y values") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(path));
}
