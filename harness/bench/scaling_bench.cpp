#include "harness/bench/scaling_bench.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "harness/eval/metrics.h"
#include "harness/run/run_loop.h"
#include "harness/run/stopwatch.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/simulation_run.h"
#include "localizer/correlative_scan_matcher.h"
#include "localizer/likelihood_field.h"

namespace hallway::harness {
namespace {

ScalingRow measure(const Scenario& base, double length_m, int beams, double drive_m) {
  Scenario sc = base;
  sc.world = long_corridor(length_m);
  sc.name = "corridor" + std::to_string(int(length_m));
  sc.sim.start = {1.0, 0.0, 0.0};
  sc.sim.waypoints = {Eigen::Vector2d(1.0 + std::min(drive_m, length_m - 2.0), 0.0)};
  sc.sim.kidnaps.clear();
  sc.sim.lidar.resolution_rad = sc.sim.lidar.fov_rad / double(beams - 1);
  ScalingRow row;
  row.length_m = length_m;
  row.beams = sc.sim.lidar.beams();
  auto t0 = Clock::now();
  const localizer::OccupancyGrid grid = sim::world_map(sc.world, sc.map_resolution_m);
  row.map_ms = ms_since(t0);
  row.map_width = grid.width;
  row.map_height = grid.height;
  t0 = Clock::now();
  const localizer::LikelihoodField field = localizer::make_likelihood_field(grid, sc.localizer.field);
  const localizer::CorrelativeScanMatcher tables(field, sc.localizer.csm);  // what each csm variant builds
  row.field_ms = ms_since(t0);
  const RunRecord sim_only = run_simulation(sc, sc.seeds.front(), {"odometry"}, {field, nullptr});
  row.scans = sim_only.stamps_s.size();
  row.scans_per_s = double(row.scans) / std::max(sim_only.source_wall_time_s, 1e-9);
  const RunRecord run = run_simulation(sc, sc.seeds.front(), {"csm"}, {field, nullptr});
  const VariantMetrics m = score_run(run).variants.at("csm");
  row.median_ms_per_scan = m.median_ms_per_scan;
  row.mean_ms_per_scan = m.mean_ms_per_scan;
  row.matching_rate = m.matching_rate;
  row.rmse_translation_m = m.rmse_translation_m;
  return row;
}

Json row_json(const ScalingRow& r) {
  Json j = Json::object();
  j["length_m"] = r.length_m;
  j["beams"] = r.beams;
  j["map_width"] = r.map_width;
  j["map_height"] = r.map_height;
  j["map_cells"] = double(r.map_width) * double(r.map_height);
  j["map_ms"] = r.map_ms;
  j["field_ms"] = r.field_ms;
  j["sim_scans_per_s"] = r.scans_per_s;
  j["scans"] = int(r.scans);
  j["median_ms_per_scan"] = r.median_ms_per_scan;
  j["mean_ms_per_scan"] = r.mean_ms_per_scan;
  j["matching_rate"] = r.matching_rate;
  j["rmse_translation_m"] = r.rmse_translation_m;
  return j;
}

}  // namespace

sim::WorldDef long_corridor(double length_m) {
  sim::WorldDef world;
  world.name = "corridor" + std::to_string(int(length_m));
  world.file = "(bench scaling)";
  std::mt19937 rng(1);  // the door spacing: the same for every length, so 70 m is 7 km's first 70 m
  std::uniform_real_distribution<double> jitter(-1.5, 1.5), recess(0.12, 0.18);
  sim::WallDef south, north;
  south.from = {0.0, -1.0};
  south.to = {length_m, -1.0};
  south.side = sim::WallDef::Side::kRight;
  north.from = {0.0, 1.0};
  north.to = {length_m, 1.0};
  north.side = sim::WallDef::Side::kLeft;
  int door = 0;
  for (double at = 4.0; at + 2.5 < length_m; at += 3.5, ++door) {
    const double centre = at + 0.3 * jitter(rng);
    const double depth = recess(rng);
    sim::OpeningDef opening{centre, 0.9, door % 5 == 2 ? 0.0 : depth, 0.05};
    (door % 2 == 0 ? south : north).openings.push_back(opening);
  }
  for (const auto& wall : {south, north}) sim::add_wall(wall, world.geometry);
  sim::add_wall({{0.0, -1.2}, {0.0, 1.2}, 0.2, sim::WallDef::Side::kLeft, {}}, world.geometry);
  sim::add_wall({{length_m, -1.2}, {length_m, 1.2}, 0.2, sim::WallDef::Side::kRight, {}}, world.geometry);
  for (double at = 2.6; at + 1.0 < length_m; at += 17.0 + jitter(rng))
    world.geometry.circles.push_back({Eigen::Vector2d(at, int(at) % 2 ? 0.9 : -0.9), 0.09});
  return world;
}

ScalingResult run_scaling_bench(const ScalingConfig& config) {
  const Scenario base = load_scenario(config.base_scenario);
  ScalingResult result;
  for (const double length : config.lengths_m) {
    std::fprintf(stderr, "bench scaling: %.0f m corridor\n", length);
    result.lengths.push_back(measure(base, length, base.sim.lidar.beams(), config.drive_m));
  }
  for (const int beams : config.beams) {
    std::fprintf(stderr, "bench scaling: %d beams\n", beams);
    result.beams.push_back(measure(base, config.lengths_m.front(), beams, config.drive_m));
  }
  return result;
}

std::string scaling_table(const ScalingResult& result) {
  std::string out;
  char line[320];
  auto add = [&](const ScalingRow& r) {
    std::snprintf(line, sizeof line, "%9.0f %6d %8d x %-4d %9.0f %9.0f %10.0f %10.3f %10.3f %8.3f %10.4f\n", r.length_m,
                  r.beams, r.map_width, r.map_height, r.map_ms, r.field_ms, r.scans_per_s, r.median_ms_per_scan,
                  r.mean_ms_per_scan, r.matching_rate, r.rmse_translation_m);
    out += line;
  };
  std::snprintf(line, sizeof line, "%9s %6s %15s %9s %9s %10s %10s %10s %8s %10s\n", "length m", "beams", "map cells",
                "map ms", "field ms", "sim scan/s", "median ms", "mean ms", "match", "rmse m");
  const std::string header = line;
  out += "csm, a 60 m drive per corridor; time per scan against corridor length\n";
  out += header;
  for (const auto& r : result.lengths) add(r);
  out += "\ntime per scan against beam count (shortest corridor)\n";
  out += header;
  for (const auto& r : result.beams) add(r);
  if (result.lengths.size() >= 2) {
    const auto &a = result.lengths.front(), &b = result.lengths.back();
    std::snprintf(line, sizeof line,
                  "\n%.0f m over %.0f m: time per scan %.2fx, simulation throughput %.2fx (1.5x allowed)\n", b.length_m,
                  a.length_m, b.median_ms_per_scan / a.median_ms_per_scan, a.scans_per_s / b.scans_per_s);
    out += line;
  }
  return out;
}

Json scaling_json(const ScalingResult& result) {
  Json j = Json::object();
  Json lengths = Json::array(), beams = Json::array();
  for (const auto& r : result.lengths) lengths.push_back(row_json(r));
  for (const auto& r : result.beams) beams.push_back(row_json(r));
  j["lengths"] = lengths;
  j["beams"] = beams;
  if (result.lengths.size() >= 2) {
    const auto &a = result.lengths.front(), &b = result.lengths.back();
    j["time_ratio_longest_over_shortest"] = b.median_ms_per_scan / a.median_ms_per_scan;
    j["sim_throughput_ratio_shortest_over_longest"] = a.scans_per_s / b.scans_per_s;
  }
  return j;
}

}  // namespace hallway::harness
