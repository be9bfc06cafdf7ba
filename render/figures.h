// Headless figures (OSMesa + OpenCV) drawn from plain data: no Box2D, no localizer internals.
// Every function renders off-screen on the CPU (Mesa llvmpipe) and writes one PNG.
// Same input gives byte-identical PNGs.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hallway::render {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0;
};

// An occupancy grid in map coordinates. cells is row-major, row 0 at the lowest y (map frame),
// values: 0 free ... 100 occupied, 255 unknown (the ROS OccupancyGrid convention).
struct GridLayer {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  double origin_x_m = 0.0;  // map coordinates of the lower-left corner of cell (0, 0)
  double origin_y_m = 0.0;
  std::vector<std::uint8_t> cells;
};

struct Polyline {
  std::string label;
  Color color;
  std::vector<std::array<double, 2>> points_m;  // (x, y) in metres, map frame
  float width_px = 2.0f;
};

// A set of points drawn as small discs (e.g. keyframes, or poses judged "long straight").
struct PointSet {
  std::string label;
  Color color;
  std::vector<std::array<double, 2>> points_m;
  float radius_px = 3.0f;
};

// A window of the map frame in metres; set when x0_m < x1_m and y0_m < y1_m.
struct ViewBox {
  double x0_m = 0.0, y0_m = 0.0, x1_m = 0.0, y1_m = 0.0;
  bool valid() const { return x0_m < x1_m && y0_m < y1_m; }
};

struct TrajectoryFigure {
  std::string title;
  GridLayer map;                // may be empty (width 0): then the extent of the lines is used
  std::vector<Polyline> lines;  // drawn in order, later on top; start and end markers on each
  // Drawn under every line, so that reference dots never hide an estimate.
  std::vector<PointSet> points;
  // Indices into `lines` of the estimates a reader must tell apart (the localizers; not the
  // reference, not dead reckoning, whose metres of drift would always be "where they differ
  // most"). Lines of equal length are taken as sampled at the same instants. When these lie on
  // top of each other at the overview's scale, write_trajectory_png adds a zoom panel below the
  // overview on the window where they differ most, and a box on the overview marks it.
  std::vector<int> compare_lines;
  ViewBox view;                   // when valid, the metres to show instead of the map's extent
  bool start_end_markers = true;  // the markers and their legend entries
  // Index into `lines` of the reference (ground truth) that the zoom measures each compared
  // estimate's along-route offset against, at the peak pose; -1: none (a replay's keyframes).
  int reference_line = -1;
  std::string x_title = "x [m]", y_title = "y [m]";  // the axes' titles
};

// Points (x[i], y[i]) for i below the shorter of the two; with x empty, x is the index of y.
// Non-finite values break the line; a point without finite neighbours is drawn as a dot.
struct Series {
  std::string label;
  Color color;
  std::vector<double> x;
  std::vector<double> y;
};

struct PlotFigure {
  std::string title;
  std::string x_label;  // with units, e.g. "pose index"
  std::string y_label;  // with units, e.g. "translation error [m]"
  std::vector<Series> series;
  // When finite and above the data's lower end: the top of the y axis, as given (no headroom), so
  // that the strips of a small-multiples stack share one y axis. Values above it are clipped.
  double y_max = NAN;
  double aspect = 0.42;  // plot height over width, in [0.05, 2]
};

// One row per variant along the pose index: cell i is coloured when flags[i] is non-zero.
struct StripRow {
  std::string label;
  Color color;
  std::vector<std::uint8_t> flags;
};

struct StripFigure {
  std::string title;
  std::string x_label;  // e.g. "pose index"
  std::vector<StripRow> rows;
};

struct FigureOptions {
  int width_px = 1600;  // total width; height follows the content (map aspect ratio kept)
  int font_px = 16;     // text height, at least 12
  // width_px outside [kMinWidthPx, kMaxWidthPx] is rejected; font_px is clamped to [12, 64].
  // The colours are options so that callers (and tests) know what to expect in the pixels.
  Color background{255, 255, 255};
  Color map_free{250, 250, 250};     // cell value 0; values 1..100 blend towards map_occupied
  Color map_occupied{40, 40, 40};    // cell value 100
  Color map_unknown{205, 205, 205};  // cell value 255 (and any value above 100)
  Color text{30, 30, 30};
};

constexpr int kMinWidthPx = 200;
constexpr int kMaxWidthPx = 8000;

struct RenderResult {
  bool ok = false;
  std::string error;  // why, when !ok (e.g. the PNG could not be written)
  int width_px = 0;
  int height_px = 0;
  double elapsed_ms = 0.0;
};

// ---- Layouts: where things land in the image, so that callers and tests can locate them. ----
// All in image pixels, column to the right and row 0 at the top. A continuous coordinate c lies
// in pixel floor(c), pixel (c, r) covering [c, c + 1) x [r, r + 1).

struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;
};

// The parts of an axes figure. Bands that a figure does not use have zero size.
struct FigureBands {
  PixelRect panel;  // the whole figure (one panel of a panel figure)
  PixelRect title;
  PixelRect legend;  // entries flow left to right; a trajectory's scale bar comes last
  PixelRect plot;    // data area inside the axes frame
  PixelRect x_tick_labels;
  PixelRect x_title;
  PixelRect y_tick_labels;  // row labels of a strip figure
  PixelRect y_title;
};

// A legend entry as drawn: its label and the pixels of its swatch (its glyph, in its colour).
struct LegendItem {
  std::string label;
  Color color;
  PixelRect swatch;
};

struct TrajectoryLayout {
  int width_px = 0;
  int height_px = 0;  // of the whole image: with a zoom panel below the overview, that included
  FigureBands bands;
  // The metres visible in bands.plot; equal metres per pixel on x and y.
  double min_x_m = 0.0, max_x_m = 1.0, min_y_m = 0.0, max_y_m = 1.0;
  double px_per_m = 1.0;
  double x_tick_step_m = 1.0, y_tick_step_m = 1.0;
  double scale_bar_m = 1.0;
  std::vector<LegendItem> legend;  // in bands.legend, left to right and row by row
  // Map frame metres to continuous image coordinates {column, row}.
  std::array<double, 2> to_pixel(double x_m, double y_m) const;
};

struct PlotLayout {
  int width_px = 0;
  int height_px = 0;
  FigureBands bands;
  double min_x = 0.0, max_x = 1.0, min_y = 0.0, max_y = 1.0;  // the values at the plot's edges
  double x_tick_step = 1.0, y_tick_step = 1.0;
  std::array<double, 2> to_pixel(double x, double y) const;  // {column, row}
};

struct StripLayout {
  int width_px = 0;
  int height_px = 0;
  FigureBands bands;            // plot = union of the strips
  std::vector<PixelRect> rows;  // one strip per StripRow, top to bottom
  int cells = 0;                // pose indices 0 .. cells - 1 along x
  double x_tick_step = 1.0;
  double to_column(double index) const;  // continuous column of the centre of cell `index`
};

// Layouts use font_px clamped as above and width_px clamped to [kMinWidthPx, kMaxWidthPx].
TrajectoryLayout trajectory_layout(const TrajectoryFigure& fig, const FigureOptions& opt);
// One layout per panel, panels side by side in one image of opt.width_px, all of equal height.
std::vector<TrajectoryLayout> trajectory_panels_layout(const std::vector<TrajectoryFigure>& panels,
                                                       const FigureOptions& opt);

// Where the compared estimates (TrajectoryFigure::compare_lines) differ most. The spread at pose
// i is the largest distance of an estimate's pose i from their mean there; it is averaged over a
// short run of poses (a hundredth of the route, 1 to 25 poses) so that the window shows a stretch
// where they differ rather than a single outlier. The window is centred on the estimates' mean at
// the peak and sized so that the estimates' ±spread band spans about a quarter of its height.
//
// The window follows the route: its frame has x along the route's direction at the peak (the
// estimates' mean a few poses before and after it), y across it to the left, and its origin at
// their mean at the peak. In a corridor the estimates differ mostly along the route, which an
// axis-aligned window on a diagonal corridor shows as a smear across it; in the route's frame the
// along-route difference is the distance along the panel's x axis.
struct ZoomWindow {
  // Compared estimates exist, differ, their median spread is under 3 line widths at the
  // overview's scale (they read as one line), and the zoom magnifies at least 2 times.
  bool shown = false;
  std::array<double, 2> origin_m{0.0, 0.0};                             // the zoom frame's origin, map frame
  double heading_rad = 0.0;                                             // its x axis, map frame
  std::array<double, 2> to_zoom(double x_m, double y_m) const;          // map frame -> zoom frame
  std::array<double, 2> to_map(double along_m, double across_m) const;  // zoom frame -> map frame
  ViewBox view;           // the metres of the zoom panel in the zoom frame, kZoomAspect wide per unit high
  std::size_t peak = 0;   // pose index of the largest (averaged) spread
  std::size_t first = 0;  // the route through the window: poses first .. last
  std::size_t last = 0;
  double spread_m = 0.0;       // the averaged spread at the peak
  double spread_px = 0.0;      // the same at the overview's scale
  double magnification = 1.0;  // zoom panel pixels per metre over the overview's
};

constexpr double kZoomAspect = 3.0;

struct TrajectoryZoom {
  ZoomWindow window;
  TrajectoryLayout panel;  // the zoom panel below the overview; zero size unless window.shown
};

// The zoom of write_trajectory_png, and where its panel lands in the image.
TrajectoryZoom trajectory_zoom_layout(const TrajectoryFigure& fig, const FigureOptions& opt);
PlotLayout plot_layout(const PlotFigure& fig, const FigureOptions& opt);
StripLayout strip_layout(const StripFigure& fig, const FigureOptions& opt);

// Map in grey, points, lines in their colours, legend, start/end markers, scale bar, metre axes;
// and, when the compared estimates overlap, the zoom panel below (trajectory_zoom_layout).
RenderResult write_trajectory_png(const TrajectoryFigure& fig, const FigureOptions& opt, const std::string& png_path);

// Several trajectory panels side by side (fig 14 of the paper), each with its own title.
RenderResult write_trajectory_panels_png(const std::vector<TrajectoryFigure>& panels, const FigureOptions& opt,
                                         const std::string& png_path);

// Line plot: axes, ticks, tick labels, axis titles, legend.
RenderResult write_plot_png(const PlotFigure& fig, const FigureOptions& opt, const std::string& png_path);

// Several line plots stacked top to bottom in one image of opt.width_px (e.g. a sweep's RMSE
// against each parameter, translation and rotation).
RenderResult write_plot_stack_png(const std::vector<PlotFigure>& plots, const FigureOptions& opt,
                                  const std::string& png_path);

// Strips along the pose index, one per row, with labels and an x axis.
RenderResult write_strip_png(const StripFigure& fig, const FigureOptions& opt, const std::string& png_path);

}  // namespace hallway::render
