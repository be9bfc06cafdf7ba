// The figures of a results folder, drawn from its saved files alone (map.yaml/map.pgm,
// per_scan.csv, and ground_truth.tum of a simulated run or keyframes.csv of a log replay), so
// `hallway figures DIR` redraws exactly what a run or a replay drew.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hallway::harness {

// False when hallway was built without figures (CMake HALLWAY_BUILD_RENDER=OFF, no OSMesa): the
// functions below then throw IoError saying so, and runs and replays write no PNG.
bool figures_built();

// Draws trajectory.png, translation_error.png, rotation_error.png, environment.png and, where
// both CSM- and ICP-based fusion ran, fusion_comparison.png. A run's errors are taken at every pose
// against ground_truth.tum; a replay's (a folder with keyframes.csv) at the held-out keyframes,
// and its trajectory figure shows the keyframes as dots. The error figures are small multiples (a
// strip per variant, one y axis) against the distance travelled. A replay without a reference
// (neither file) gets no error figures but agreement.png, each variant's distance from csm.
// Returns the file names written.
// Throws std::runtime_error naming the file when a saved file is missing or malformed.
// title_name titles the figures (default: the folder's name).
std::vector<std::string> draw_results_figures(const std::filesystem::path& dir, int width_px = 1600,
                                              const std::string& title_name = "");

}  // namespace hallway::harness

namespace hallway::harness {

// world.png of a world file: its rasterized map at 0.05 m, for checking a world by eye. Returns
// the path written: out_dir/world.png.
std::string draw_world_figure(const std::string& world_yaml, const std::filesystem::path& out_dir, int width_px = 1600);

// A line plot for the figures the harness describes without render's types (a sweep's RMSE
// against each parameter): each series is one variant, drawn in the variant's colour.
struct LinePlot {
  struct Series {
    std::string variant;
    std::vector<double> x, y;
  };
  std::string title, x_label, y_label;  // labels with units
  std::vector<Series> series;
};

// The plots stacked in one PNG at png. Throws IoError when it cannot be drawn or written.
void write_line_plots_png(const std::vector<LinePlot>& plots, const std::string& png);

}  // namespace hallway::harness
