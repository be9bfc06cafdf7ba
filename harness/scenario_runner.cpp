#include "harness/scenario_runner.h"

#include <fstream>

#include "harness/carmen_log.h"
#include "harness/figures.h"
#include "harness/localizer_settings.h"
#include "harness/run_loop.h"
#include "harness/staged_dir.h"
#include "harness/trajectory_io.h"

namespace hallway::harness {

namespace fs = std::filesystem;

std::vector<std::uint64_t> seeds_for(const Scenario& scenario, const RunOptions& options) {
  const std::uint64_t first = options.seed ? *options.seed : scenario.seeds.front();
  const int count = options.seed ? (options.seeds ? *options.seeds : 1)
                                 : (options.seeds ? *options.seeds : int(scenario.seeds.size()));
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < count; ++i) seeds.push_back(first + std::uint64_t(i));
  return seeds;
}

std::vector<std::string> variants_for(const Scenario& scenario, const RunOptions& options) {
  return options.variants.empty() ? scenario.variants : options.variants;
}

namespace {

// sensors.clf: the simulated readings as a CARMEN log. The robot pose of each line is the
// odometry (what a real robot would log); the laser mount is stated in the header.
class SensorLog {
 public:
  explicit SensorLog(const fs::path& path, const sim::LidarDef& lidar) : out_(path, std::ios::binary) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    char header[256];
    std::snprintf(header, sizeof header,
                  "# hallway simulated log: ODOM at the odometry rate, ROBOTLASER1 per scan\n"
                  "# laser mount on the robot (x y theta): %.6f %.6f %.6f\n",
                  lidar.T_base_laser.x, lidar.T_base_laser.y, lidar.T_base_laser.theta);
    out_ << header;
  }
  void add(const sim::Reading& r) {
    line_.clear();
    if (r.kind == sim::Reading::Kind::kOdometry)
      write_carmen_odom_line(line_, r.odom, r.stamp_s);
    else
      write_carmen_robotlaser1_line(line_, *r.scan, r.odom);
    out_ << line_;
  }
  void close(const fs::path& path) {
    if (!out_.flush()) throw std::runtime_error("cannot write " + path.string());
  }

 private:
  std::ofstream out_;
  std::string line_;
};

}  // namespace

ScenarioResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  ScenarioResult result;
  result.name = scenario.name;
  result.description = scenario.description;
  result.variants = variants_for(scenario, options);
  const localizer::OccupancyGrid grid = scenario_map(scenario);
  const localizer::LikelihoodField field = localizer::make_likelihood_field(grid, scenario.localizer.field);
  const auto global = make_recovery_search(grid, scenario.localizer);

  StagedDir dir(options.out / scenario.name);
  const fs::path clf_path = dir.path() / "sensors.clf";
  SensorLog clf(clf_path, scenario.sim.lidar);
  bool first = true;
  for (const std::uint64_t seed : seeds_for(scenario, options)) {
    RunHooks hooks;
    hooks.on_progress = options.progress;
    if (first) hooks.on_reading = [&clf](const sim::Reading& r) { clf.add(r); };
    RunRecord run = run_simulation(scenario, seed, result.variants, {field, global.get()}, hooks);
    if (first) {
      // The first seed's run is the one whose files sit in the folder; all seeds are scored.
      clf.close(clf_path);
      write_text_file(dir.path() / "ground_truth.tum", tum_text(run.stamps_s, run.truth));
      // Dead reckoning in the map frame (the `odometry` variant's track, written even when that
      // variant does not run).
      std::vector<localizer::Pose2> dead_reckoning;
      for (const auto& odom : run.odometry) dead_reckoning.push_back(scenario.sim.start * odom);
      write_text_file(dir.path() / "odometry.tum", tum_text(run.stamps_s, dead_reckoning));
      for (const auto& track : run.variants) {
        if (track.name == "odometry") continue;
        std::vector<localizer::Pose2> poses;
        for (const auto& s : track.scans) poses.push_back(s.estimate.pose);
        write_text_file(dir.path() / (track.name + ".tum"), tum_text(run.stamps_s, poses));
      }
      write_text_file(dir.path() / "per_scan.csv", per_scan_csv(run));
      write_text_file(dir.path() / "timing.csv", timing_csv(run));
      if (!scenario.sim.kidnaps.empty()) {
        std::vector<KidnapEvent> events;
        for (const sim::Kidnap& k : scenario.sim.kidnaps) events.push_back({k.at_s, k.pose});
        write_text_file(dir.path() / "kidnaps.csv", kidnaps_csv(run, events));
      }
      write_map(dir.path(), grid);
    }
    result.seeds.push_back(score_run(run));
    run.variants.clear();  // the summaries stay; the per-scan tracks are written already
    result.runs.push_back(std::move(run));
    first = false;
  }
  result.mean = mean_over_seeds(result.seeds, result.variants);
  result.checks = check_expectations(scenario.expect, result.mean);
  for (const auto& c : result.checks) result.passed = result.passed && c.passed;
  if (options.figures) result.figures = draw_results_figures(dir.path(), 1600, scenario.name);
  Json metrics = metrics_json(result, scenario.expect);
  // The resolved `localizer:` block, every key (localizer_settings.h), so a figure can be re-run.
  metrics["localizer_config"] = localizer_config_json({scenario.map_resolution_m, scenario.localizer});
  write_text_file(dir.path() / "metrics.json", metrics.dump());
  write_text_file(dir.path() / "report.md", report_markdown(result, scenario.expect));
  dir.commit();
  return result;
}

}  // namespace hallway::harness
