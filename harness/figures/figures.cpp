#include "harness/figures/figures.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "harness/eval/metrics.h"
#include "harness/eval/report_writer.h"
#include "harness/figures/figure_parts.h"
#include "harness/formats/csv.h"
#include "harness/formats/dataset.h"
#include "harness/formats/staged_dir.h"
#include "harness/formats/trajectory_io.h"
#include "render/figures.h"
#include "sim/map_server.h"
#include "sim/world_loader.h"

namespace hallway::harness {

namespace fs = std::filesystem;
using figure_parts::check;
using figure_parts::distance_travelled;
using figure_parts::draw_agreement_figure;
using figure_parts::draw_error_figures;
using figure_parts::draw_kidnap_figure;
using figure_parts::ErrorCurves;
using figure_parts::kTeleportStepM;
using figure_parts::variant_color;

bool figures_built() { return true; }

namespace {

render::GridLayer grid_layer(const localizer::OccupancyGrid& grid) {
  render::GridLayer layer;
  layer.width = grid.width;
  layer.height = grid.height;
  layer.resolution_m = grid.resolution_m;
  layer.origin_x_m = grid.origin_m.x();
  layer.origin_y_m = grid.origin_m.y();
  layer.cells = grid.cells;
  return layer;
}

// Ground truth is drawn first and wider, so it shows as a red band under the estimates.
render::Polyline polyline(const std::string& label, const std::vector<localizer::Pose2>& poses) {
  render::Polyline line;
  line.label = label;
  line.color = variant_color(label);
  line.width_px = label == "ground_truth" ? 5.0f : 1.8f;
  for (const auto& p : poses) line.points_m.push_back({p.x, p.y});
  return line;
}

}  // namespace

namespace {

// What the estimates are drawn against: ground truth as a line under them (a simulated run), or
// the keyframes as dots under them (a log replay).
struct Reference {
  std::vector<render::Polyline> lines;
  std::vector<render::PointSet> points;
};

render::TrajectoryFigure trajectory_figure(const std::string& title, const render::GridLayer& map,
                                           const Reference& reference) {
  render::TrajectoryFigure fig;
  fig.title = title;
  fig.map = map;
  fig.lines = reference.lines;
  fig.points = reference.points;
  return fig;
}

void draw_environment_figure(const fs::path& dir, const std::string& name, const PerScan& table,
                             const render::FigureOptions& opt, std::vector<std::string>& written) {
  render::StripFigure env;
  env.title = name + ": scans judged long straight (Algorithm 3)";
  env.x_label = "pose index";
  for (const auto& v : table.variants) env.rows.push_back({v, variant_color(v), table.long_straight.at(v)});
  check(render::write_strip_png(env, opt, (dir / "environment.png").string()));
  written.push_back("environment.png");
}

void draw_fusion_comparison(const fs::path& dir, const render::GridLayer& map, const Reference& reference,
                            const PerScan& table, const render::FigureOptions& opt, std::vector<std::string>& written) {
  if (!table.poses.count("csm_linefit") || !table.poses.count("icp_ransac")) return;
  std::vector<render::TrajectoryFigure> panels;
  for (const char* v : {"csm_linefit", "icp_ransac"}) {
    const std::string kind = std::string(v) == "csm_linefit" ? "CSM" : "ICP";
    panels.push_back(trajectory_figure(kind + "-based fusion (" + v + ")", map, reference));
    panels.back().lines.push_back(polyline(v, table.poses.at(v)));
  }
  check(render::write_trajectory_panels_png(panels, opt, (dir / "fusion_comparison.png").string()));
  written.push_back("fusion_comparison.png");
}

// The figures of a results folder, whatever its source.
std::vector<std::string> draw_figures(const fs::path& dir, const std::string& name,
                                      const localizer::OccupancyGrid& grid, const Reference& reference,
                                      const PerScan& table, const ErrorCurves& curves, int width_px) {
  render::FigureOptions opt;
  opt.width_px = width_px;
  std::vector<std::string> written;
  const render::GridLayer map = grid_layer(grid);
  render::TrajectoryFigure traj = trajectory_figure(name + ": trajectories", map, reference);
  if (!reference.lines.empty()) traj.reference_line = 0;  // ground truth: the zoom's along-route offsets
  for (const auto& v : table.variants) {
    // The localizers are the estimates to tell apart; dead reckoning's drift would always be
    // "where they differ most" (see render::TrajectoryFigure::compare_lines).
    if (v != "odometry") traj.compare_lines.push_back(int(traj.lines.size()));
    traj.lines.push_back(polyline(v, table.poses.at(v)));
  }
  check(render::write_trajectory_png(traj, opt, (dir / "trajectory.png").string()));
  written.push_back("trajectory.png");
  if (!curves.variants.empty()) draw_error_figures(dir, name, curves, opt, written);
  draw_environment_figure(dir, name, table, opt, written);
  draw_fusion_comparison(dir, map, reference, table, opt, written);
  return written;
}

// A simulated run: errors at every pose against ground_truth.tum.
std::vector<std::string> draw_run_figures(const fs::path& dir, const std::string& name, int width_px) {
  std::vector<double> stamps;
  std::vector<localizer::Pose2> truth;
  read_tum(dir / "ground_truth.tum", stamps, truth);
  const PerScan table = read_per_scan(dir / "per_scan.csv");
  if (table.index.size() != truth.size())
    throw std::runtime_error((dir / "per_scan.csv").string() + ": " + std::to_string(table.index.size()) +
                             " rows, but ground_truth.tum beside it has " + std::to_string(truth.size()) + " poses");
  Reference reference;
  reference.lines.push_back(polyline("ground_truth", truth));
  ErrorCurves curves;
  curves.x_label = "distance travelled [m] (along the ground truth)";
  curves.variants = table.variants;
  const std::vector<double> travelled = distance_travelled(truth, kTeleportStepM);
  for (const auto& v : table.variants) {
    curves.errors[v] = pose_errors(table.poses.at(v), truth);
    curves.x[v].assign(travelled.begin(), travelled.begin() + long(curves.errors[v].translation_m.size()));
  }
  std::vector<std::string> written =
      draw_figures(dir, name, sim::load_ros_map((dir / "map.yaml").string()), reference, table, curves, width_px);
  draw_kidnap_figure(dir, name, stamps, truth, table, width_px, written);
  return written;
}

// The part of a log's map that holds occupied cells, plus margin_m: rays of no-returns clear free
// space far beyond the walls (30 m), which would otherwise shrink the building in the figure.
localizer::OccupancyGrid crop_to_occupied(const localizer::OccupancyGrid& grid, double margin_m) {
  int x0 = grid.width, y0 = grid.height, x1 = -1, y1 = -1;
  for (int iy = 0; iy < grid.height; ++iy)
    for (int ix = 0; ix < grid.width; ++ix)
      if (grid.at(ix, iy) == localizer::kOccupied) {
        x0 = std::min(x0, ix), x1 = std::max(x1, ix), y0 = std::min(y0, iy), y1 = std::max(y1, iy);
      }
  if (x1 < 0) return grid;
  const int m = int(std::ceil(margin_m / grid.resolution_m));
  x0 = std::max(0, x0 - m), y0 = std::max(0, y0 - m);
  x1 = std::min(grid.width - 1, x1 + m), y1 = std::min(grid.height - 1, y1 + m);
  localizer::OccupancyGrid out;
  out.width = x1 - x0 + 1;
  out.height = y1 - y0 + 1;
  out.resolution_m = grid.resolution_m;
  out.origin_m = grid.origin_m + grid.resolution_m * Eigen::Vector2d(x0, y0);
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) out.cells.push_back(grid.at(ix, iy));
  return out;
}

render::PointSet keyframe_points(const std::string& label, render::Color color, float radius_px,
                                 const std::vector<Keyframe>& keyframes) {
  render::PointSet set{label, color, {}, radius_px};
  for (const Keyframe& k : keyframes) set.points_m.push_back({k.pose.x, k.pose.y});
  return set;
}

// A log replay: errors at the held-out keyframes of keyframes.csv. Dead reckoning is drawn in the
// trajectory figure but left out of the error figures, whose scale it would set alone (tens of
// metres after a few minutes of a real log).
std::vector<std::string> draw_replay_figures(const fs::path& dir, const std::string& name, int width_px) {
  const std::vector<Keyframe> keyframes = read_keyframes_csv(dir / "keyframes.csv");
  const PerScan table = read_per_scan(dir / "per_scan.csv");
  const KeyframeSplit split = split_keyframes(keyframes);
  Reference reference;
  // Small, and drawn under the estimates: each dot only needs to peek out beside a 1.8 px line.
  // Light magenta is no variant's colour, and stands out from the map's greys (grey did not) and
  // from the dark estimate lines over it.
  reference.points.push_back(keyframe_points("map keyframes", {255, 70, 255}, 2.5f, split.map));
  reference.points.push_back(
      keyframe_points("held-out keyframes", variant_color("ground_truth"), 2.5f, split.held_out));
  ErrorCurves curves;
  curves.x_label = "distance travelled [m] (along the keyframes)";
  curves.where = " at the held-out keyframes";
  std::vector<localizer::Pose2> keyframe_path;
  for (const Keyframe& k : keyframes) keyframe_path.push_back(k.pose);
  const std::vector<double> travelled = distance_travelled(keyframe_path, INFINITY);  // a log has no jumps
  // Rows by scan index: a faulted replay (--every N) leaves gaps between the indices.
  const auto row_of = [&](std::size_t scan) -> std::optional<std::size_t> {
    const auto it = std::lower_bound(table.index.begin(), table.index.end(), scan);
    if (it == table.index.end() || *it != scan) return std::nullopt;
    return std::size_t(it - table.index.begin());
  };
  for (const auto& v : table.variants) {
    curves.variants.push_back(v);
    std::vector<localizer::Pose2> estimate, reference_poses;
    for (std::size_t k = 0; k < split.held_out.size(); ++k) {
      const std::optional<std::size_t> found = row_of(split.held_out[k].scan_index);
      if (!found) continue;
      const std::size_t row = *found;
      estimate.push_back(table.poses.at(v)[row]);
      reference_poses.push_back(split.held_out[k].pose);
      curves.x[v].push_back(travelled[split.held_out_numbers[k]]);
    }
    curves.errors[v] = pose_errors(estimate, reference_poses);
  }
  const localizer::OccupancyGrid map = crop_to_occupied(sim::load_ros_map((dir / "map.yaml").string()), 2.0);
  return draw_figures(dir, name, map, reference, table, curves, width_px);
}

// A replay without a reference (--map): the tracks on the map, no error figures, and agreement.png.
std::vector<std::string> draw_unreferenced_figures(const fs::path& dir, const std::string& name, int width_px) {
  const PerScan table = read_per_scan(dir / "per_scan.csv");
  const localizer::OccupancyGrid map = crop_to_occupied(sim::load_ros_map((dir / "map.yaml").string()), 2.0);
  std::vector<std::string> written = draw_figures(dir, name, map, Reference{}, table, ErrorCurves{}, width_px);
  draw_agreement_figure(dir, name, table, width_px, written);
  return written;
}

}  // namespace

std::vector<std::string> draw_results_figures(const fs::path& dir, int width_px, const std::string& title_name) {
  const std::string name = title_name.empty() ? dir.filename().string() : title_name;
  if (fs::exists(dir / "keyframes.csv")) return draw_replay_figures(dir, name, width_px);
  if (fs::exists(dir / "ground_truth.tum")) return draw_run_figures(dir, name, width_px);
  return draw_unreferenced_figures(dir, name, width_px);
}

}  // namespace hallway::harness

namespace hallway::harness {

std::string draw_world_figure(const std::string& world_yaml, const fs::path& out_dir, int width_px) {
  const sim::WorldDef world = sim::load_world(world_yaml);
  render::TrajectoryFigure fig;
  fig.title = "world " + world.name + " (" + world_yaml + ")";
  fig.map = grid_layer(sim::world_map(world, 0.05));
  render::FigureOptions opt;
  opt.width_px = width_px;
  fs::create_directories(out_dir);
  const fs::path path = out_dir / "world.png";
  check(render::write_trajectory_png(fig, opt, path.string()));
  return path.string();
}

}  // namespace hallway::harness
