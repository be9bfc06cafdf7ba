#include "harness/figures.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "harness/metrics.h"
#include "harness/trajectory_io.h"
#include "sim/world_loader.h"

namespace hallway::harness {

namespace fs = std::filesystem;

render::Color variant_color(const std::string& name) {
  static const std::map<std::string, render::Color> fixed{
      {"ground_truth", {220, 30, 30}},  {"csm", {30, 90, 220}},         {"csm_linefit", {75, 0, 130}},
      {"odometry", {240, 150, 20}},     {"icp_ransac", {20, 160, 60}},  {"csm_info", {0, 170, 190}}};
  if (const auto it = fixed.find(name); it != fixed.end()) return it->second;
  // Others: a stable colour from the name.
  std::uint32_t h = 2166136261u;
  for (const char c : name) h = (h ^ std::uint8_t(c)) * 16777619u;
  return {std::uint8_t(60 + h % 150), std::uint8_t(60 + (h >> 8) % 150), std::uint8_t(60 + (h >> 16) % 150)};
}

namespace {

struct PerScan {
  std::vector<std::string> variants;
  std::map<std::string, std::vector<localizer::Pose2>> poses;
  std::map<std::string, std::vector<std::uint8_t>> long_straight;
};

PerScan read_per_scan(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open file");
  PerScan table;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> columns;
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) columns.push_back(c);
  const std::size_t fields = 7;
  if (columns.size() < 2 || (columns.size() - 2) % fields != 0)
    throw std::runtime_error(path.string() + ":1: unexpected header");
  for (std::size_t c = 2; c < columns.size(); c += fields) {
    const std::string name = columns[c].substr(0, columns[c].rfind('.'));
    table.variants.push_back(name);
  }
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() != columns.size())
      throw std::runtime_error(path.string() + ":" + std::to_string(number) + ": expected " +
                               std::to_string(columns.size()) + " columns");
    for (std::size_t k = 0; k < table.variants.size(); ++k) {
      const std::size_t c = 2 + k * fields;
      table.poses[table.variants[k]].push_back({v[c], v[c + 1], v[c + 2]});
      table.long_straight[table.variants[k]].push_back(v[c + 4] != 0.0 ? 1 : 0);
    }
  }
  return table;
}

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

void check(const render::RenderResult& r) {
  if (!r.ok) throw std::runtime_error(r.error);
}

}  // namespace

std::vector<std::string> draw_results_figures(const fs::path& dir, int width_px, const std::string& title_name) {
  const localizer::OccupancyGrid grid = sim::load_ros_map((dir / "map.yaml").string());
  std::vector<double> stamps;
  std::vector<localizer::Pose2> truth;
  read_tum(dir / "ground_truth.tum", stamps, truth);
  const PerScan table = read_per_scan(dir / "per_scan.csv");
  render::FigureOptions opt;
  opt.width_px = width_px;
  std::vector<std::string> written;
  const std::string name = title_name.empty() ? dir.filename().string() : title_name;

  render::TrajectoryFigure traj;
  traj.title = name + ": trajectories";
  traj.map = grid_layer(grid);
  traj.lines.push_back(polyline("ground_truth", truth));
  for (const auto& v : table.variants) traj.lines.push_back(polyline(v, table.poses.at(v)));
  check(render::write_trajectory_png(traj, opt, (dir / "trajectory.png").string()));
  written.push_back("trajectory.png");

  render::PlotFigure trans, rot;
  trans.title = name + ": translation error (eq 11 terms)";
  trans.x_label = "pose index";
  trans.y_label = "translation error [m]";
  rot.title = name + ": rotation error (eq 12 terms)";
  rot.x_label = "pose index";
  rot.y_label = "rotation error [deg]";
  for (const auto& v : table.variants) {
    const PoseErrors e = pose_errors(table.poses.at(v), truth);
    render::Series st{v, variant_color(v), {}, e.translation_m}, sr{v, variant_color(v), {}, e.rotation_deg};
    for (std::size_t i = 0; i < e.translation_m.size(); ++i) {
      st.x.push_back(double(i));
      sr.x.push_back(double(i));
    }
    trans.series.push_back(st);
    rot.series.push_back(sr);
  }
  check(render::write_plot_png(trans, opt, (dir / "translation_error.png").string()));
  check(render::write_plot_png(rot, opt, (dir / "rotation_error.png").string()));
  written.push_back("translation_error.png");
  written.push_back("rotation_error.png");

  render::StripFigure env;
  env.title = name + ": scans judged long straight (Algorithm 3)";
  env.x_label = "pose index";
  for (const auto& v : table.variants) env.rows.push_back({v, variant_color(v), table.long_straight.at(v)});
  check(render::write_strip_png(env, opt, (dir / "environment.png").string()));
  written.push_back("environment.png");

  if (table.poses.count("csm_linefit") && table.poses.count("icp_ransac")) {
    std::vector<render::TrajectoryFigure> panels(2);
    const char* names[2] = {"csm_linefit", "icp_ransac"};
    const char* titles[2] = {"CSM-based fusion (csm_linefit)", "ICP-based fusion (icp_ransac)"};
    for (int k = 0; k < 2; ++k) {
      panels[k].title = titles[k];
      panels[k].map = traj.map;
      panels[k].lines.push_back(polyline("ground_truth", truth));
      panels[k].lines.push_back(polyline(names[k], table.poses.at(names[k])));
    }
    check(render::write_trajectory_panels_png(panels, opt, (dir / "fusion_comparison.png").string()));
    written.push_back("fusion_comparison.png");
  }
  return written;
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
