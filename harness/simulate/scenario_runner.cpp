#include "harness/simulate/scenario_runner.h"

#include <atomic>
#include <cmath>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>

#include "harness/eval/kidnaps_file.h"
#include "harness/figures/figures.h"
#include "harness/formats/carmen_log.h"
#include "harness/formats/staged_dir.h"
#include "harness/formats/trajectory_io.h"
#include "harness/run/localizer_settings.h"
#include "harness/run/parallel.h"
#include "harness/run/run_bag.h"
#include "harness/run/run_files.h"
#include "harness/run/run_loop.h"
#include "harness/run/stopwatch.h"
#include "harness/simulate/simulation_run.h"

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
  std::vector<std::string> variants = options.variants.empty() ? scenario.variants : options.variants;
  for (const auto& e : options.externals) variants.push_back(e.name);
  return variants;
}

namespace {

// sensors.clf: the simulated readings as a CARMEN log, in time order. The robot pose of each line
// is the odometry (what a real robot would log), the ROBOTLASER1 laser pose that pose ⊕ the mount.
// A PARAM block first states the mount and the laser, by the names CARMEN's param server gives
// them and GMapping's CarmenConfiguration reads (robot_frontlaser_offset, ...).
class SensorLog {
 public:
  explicit SensorLog(const fs::path& path, const sim::LidarDef& lidar) : out_(path, std::ios::binary) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    char header[512];
    std::snprintf(header, sizeof header,
                  "# hallway simulated log: ODOM at the odometry rate, ROBOTLASER1 per scan, in time order\n"
                  "# ODOM tv rv: finite differences of consecutive ODOM poses over their stamps (first line 0)\n"
                  "# ROBOTLASER1: robot pose = odometry, laser pose = robot pose + mount (the laser's centre)\n"
                  "# laser mount on the robot (x y theta): %.6f %.6f %.6f\n",
                  lidar.T_base_laser.x, lidar.T_base_laser.y, lidar.T_base_laser.theta);
    std::string text = header;
    // CARMEN's units: offsets in metres and radians, field of view and resolution in degrees.
    write_carmen_param_line(text, "robot_frontlaser_offset", lidar.T_base_laser.x);
    write_carmen_param_line(text, "robot_frontlaser_side_offset", lidar.T_base_laser.y);
    write_carmen_param_line(text, "robot_frontlaser_angular_offset", lidar.T_base_laser.theta);
    write_carmen_param_line(text, "laser_front_laser_fov",
                            localizer::rad_to_deg((lidar.beams() - 1) * lidar.resolution_rad));
    write_carmen_param_line(text, "laser_front_laser_resolution", localizer::rad_to_deg(lidar.resolution_rad));
    write_carmen_param_line(text, "robot_front_laser_max", lidar.range_max_m);
    out_ << text;
  }
  void add(const sim::Reading& r) {
    line_.clear();
    if (r.kind == sim::Reading::Kind::kOdometry) {
      const OdomVelocity v =
          last_odom_ ? odometry_velocity(last_odom_->odom, last_odom_->stamp_s, r.odom, r.stamp_s) : OdomVelocity{};
      write_carmen_odom_line(line_, r.odom, r.stamp_s, v.tv_mps, v.rv_radps);
      last_odom_ = OdomStamp{r.odom, r.stamp_s};
    } else {
      write_carmen_robotlaser1_line(line_, *r.scan, r.odom);
    }
    out_ << line_;
  }
  void close(const fs::path& path) {
    if (!out_.flush()) throw std::runtime_error("cannot write " + path.string());
  }

 private:
  struct OdomStamp {
    localizer::Pose2 odom;
    double stamp_s = 0.0;
  };
  std::ofstream out_;
  std::string line_;
  std::optional<OdomStamp> last_odom_;
};

// run.bag's readings (run/run_bag.h), as they come: the mount first, then /odom and /scan.
class BagReadings {
 public:
  BagReadings(BagWriter* bag, const localizer::Pose2& T_base_laser) : bag_(bag), mount_(T_base_laser) {}
  void add(const sim::Reading& r) {
    if (!bag_) return;
    if (!mounted_) write_bag_mount(*bag_, r.stamp_s, mount_);
    mounted_ = true;
    if (r.kind == sim::Reading::Kind::kScan) return write_bag_scan(*bag_, *r.scan);
    const OdomVelocity v = last_ ? odometry_velocity(last_->first, last_->second, r.odom, r.stamp_s) : OdomVelocity{};
    write_bag_odometry(*bag_, r.stamp_s, r.odom, v.tv_mps, v.rv_radps);
    last_ = std::pair{r.odom, r.stamp_s};
  }

 private:
  BagWriter* bag_;
  localizer::Pose2 mount_;
  bool mounted_ = false;
  std::optional<std::pair<localizer::Pose2, double>> last_;
};

// The files of the first seed's run, the ones that sit in the results folder (and its tracks in
// run.bag, when there is one).
void write_first_run(const fs::path& dir, const Scenario& scenario, const RunRecord& run,
                     const localizer::OccupancyGrid& grid, BagWriter* bag) {
  write_text_file(dir / "ground_truth.tum", tum_text(run.stamps_s, run.truth));
  // Dead reckoning in the map frame (the `odometry` variant's track, written even when that
  // variant does not run).
  std::vector<localizer::Pose2> dead_reckoning;
  for (const auto& odom : run.odometry) dead_reckoning.push_back(scenario.sim.start * odom);
  write_text_file(dir / "odometry.tum", tum_text(run.stamps_s, dead_reckoning));
  if (bag) write_bag_estimates(*bag, run, dead_reckoning);
  for (const auto& track : run.variants) {
    if (track.name == "odometry") continue;
    std::vector<localizer::Pose2> poses;
    for (const auto& s : track.scans) poses.push_back(s.estimate.pose);
    write_text_file(dir / (track.name + ".tum"), tum_text(run.stamps_s, poses));
  }
  write_text_file(dir / "per_scan.csv", per_scan_csv(run));
  write_text_file(dir / "timing.csv", timing_csv(run));
  if (!scenario.sim.kidnaps.empty()) {
    std::vector<KidnapEvent> events;
    for (const sim::Kidnap& k : scenario.sim.kidnaps) events.push_back({k.at_s, k.pose});
    write_text_file(dir / "kidnaps.csv", kidnaps_csv(run, events));
  }
  write_map(dir, grid);
}

// An external variant that failed on any seed leaves the scores of every seed, so that its mean is
// over the same seeds as the others' or not there at all; the first seed's message is kept.
void drop_failed_variants(const std::vector<std::uint64_t>& seeds,
                          const std::vector<std::vector<std::string>>& failures, ScenarioResult& result) {
  std::vector<std::string> kept;
  for (std::size_t v = 0; v < result.variants.size(); ++v) {
    std::string why;
    for (std::size_t i = 0; i < seeds.size() && why.empty(); ++i)
      if (!failures[i][v].empty()) why = "seed " + std::to_string(seeds[i]) + ": " + failures[i][v];
    if (why.empty()) {
      kept.push_back(result.variants[v]);
      continue;
    }
    result.external_failures[result.variants[v]] = why;
    for (SeedMetrics& s : result.seeds) s.variants.erase(result.variants[v]);
  }
  result.variants = kept;
}

// Progress lines of the run's tasks, one at a time.
RunHooks progress_hooks(const RunOptions& options, std::mutex& mutex) {
  RunHooks hooks;
  if (options.progress)
    hooks.on_progress = [&options, &mutex](const std::string& line) {
      const std::lock_guard<std::mutex> lock(mutex);
      options.progress(line);
    };
  return hooks;
}

// The tasks of a run, --jobs at a time: per seed `simulate(i)`, then per variant `track(i, v)`
// (queued urgent, so a seed's variants go before the next seed's simulation), and `finish(i)`
// once the last of seed i's variants is done (or right after its simulation when there are none).
// At most about `jobs` recordings are held at a time, and every result has its slot (seed,
// variant), so the outputs do not depend on jobs. The first exception in task order is rethrown
// once every task has stopped.
void run_seed_tasks(int jobs, std::size_t seeds, std::size_t variants, const std::function<void(std::size_t)>& simulate,
                    const std::function<void(std::size_t, std::size_t)>& track,
                    const std::function<void(std::size_t)>& finish) {
  FirstError error;
  std::vector<std::atomic<std::size_t>> left(seeds);
  {
    WorkQueue queue(std::max(1, jobs));
    for (std::size_t i = 0; i < seeds; ++i) {
      left[i] = variants;
      queue.push([&, i] {
        if (error.any()) return;
        try {
          simulate(i);
          if (variants == 0) finish(i);
        } catch (...) {
          error.record(i * (variants + 1), std::current_exception());
          return;
        }
        for (std::size_t v = 0; v < variants; ++v)
          queue.push(
              [&, i, v] {
                if (error.any()) return;
                try {
                  track(i, v);
                  if (--left[i] == 0) finish(i);
                } catch (...) {
                  error.record(i * (variants + 1) + 1 + v, std::current_exception());
                }
              },
              true);
      });
    }
    queue.wait();
  }
  error.rethrow();
}

// The means, the bounds and the files of a run whose seeds are scored: figures, metrics.json and
// report.md, then the folder is put in place.
void conclude(const Scenario& scenario, const RunOptions& options, StagedDir& dir, ScenarioResult& result) {
  result.mean = mean_over_seeds(result.seeds, result.variants);
  result.checks = check_expectations(scenario.expect, result.mean);
  std::size_t scans = 0;
  for (const SeedMetrics& s : result.seeds) scans += s.scans;
  if (scans == 0) fail_unmeasured(result.checks);  // no scan scored: RMSE 0 is not a result
  if (scenario.expect.route_complete) {            // a run whose robot did not get there has not shown the route
    double completed = 0.0;
    for (const RunRecord& run : result.runs) completed += run.route_finished;
    result.checks.push_back(
        check_bound("route seeds_completed >=", completed, double(result.runs.size()), /*at_most=*/false));
  }
  result.passed = result.passed && outcome_passed(result.checks, result.external_failures);
  if (options.figures) result.figures = draw_results_figures(dir.path(), 1600, scenario.name);
  Json metrics = metrics_json(result, scenario.expect);
  // The resolved `localizer:` block, every key (localizer_settings.h), so a figure can be re-run.
  metrics["localizer_config"] = localizer_config_json({scenario.map_resolution_m, scenario.localizer});
  write_text_file(dir.path() / "metrics.json", dump_json(metrics));
  write_text_file(dir.path() / "report.md", report_markdown(result, scenario.expect));
  dir.commit();
}

// Every result of a run has its slot (seed, variant): each seed's readings, kept until its last
// variant is tracked (run_seed_tasks), the tracks, and the failures of external variants.
struct SeedSlots {
  SeedSlots(std::size_t seeds, std::size_t variants)
      : recorded(seeds),
        tracks(seeds, std::vector<VariantTrack>(variants)),
        failures(seeds, std::vector<std::string>(variants)) {}
  std::vector<RecordedSimulation> recorded;
  std::vector<std::vector<VariantTrack>> tracks;
  std::vector<std::vector<std::string>> failures;
};

// Seed i is tracked by every variant: it is scored (the first seed's files written) and its
// readings freed.
void finish_seed(std::size_t i, SeedSlots& slots, const Scenario& scenario, const fs::path& dir,
                 const localizer::OccupancyGrid& grid, BagWriter* bag, ScenarioResult& result) {
  RunRecord run = std::move(slots.recorded[i].run);
  slots.recorded[i].scans = {};
  run.variants = std::move(slots.tracks[i]);
  for (const auto& [name, why] : take_failures(run))
    for (std::size_t v = 0; v < result.variants.size(); ++v)
      if (result.variants[v] == name) slots.failures[i][v] = why;
  if (i == 0) write_first_run(dir, scenario, run, grid, bag);
  result.seeds[i] = score_run(run);
  run.variants.clear();  // the summaries stay; the per-scan tracks are written already
  result.runs[i] = std::move(run);
}

}  // namespace

ScenarioResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  ScenarioResult result;
  result.name = scenario.name;
  result.description = scenario.description;
  result.variants = variants_for(scenario, options);
  const localizer::OccupancyGrid grid = scenario_map(scenario);
  const localizer::LikelihoodField field = localizer::make_likelihood_field(grid, scenario.localizer.field);
  const auto global = make_recovery_search(grid, scenario.localizer);
  const RunMap map{field, global.get()};
  const ExternalRun external_run(options.externals, options.external, grid);
  const auto t_start = Clock::now();

  StagedDir dir(options.out / scenario.name);
  const fs::path clf_path = dir.path() / "sensors.clf";
  SensorLog clf(clf_path, scenario.sim.lidar);
  const auto bag = options.write_bag ? std::make_unique<BagWriter>(dir.path() / "run.bag") : nullptr;
  BagReadings bag_readings(bag.get(), scenario.sim.lidar.T_base_laser);
  std::mutex progress_mutex;
  const RunHooks hooks = progress_hooks(options, progress_mutex);
  // Each seed is simulated once, its readings kept for its variants; the last of them scores it.
  const std::vector<std::uint64_t> seeds = seeds_for(scenario, options);
  SeedSlots slots(seeds.size(), result.variants.size());
  result.seeds.resize(seeds.size());
  result.runs.resize(seeds.size());
  run_seed_tasks(
      options.jobs, seeds.size(), result.variants.size(),
      [&](std::size_t i) {
        RunHooks h = hooks;
        if (i == 0)
          h.on_reading = [&](const sim::Reading& r) {
            clf.add(r);
            bag_readings.add(r);
          };
        slots.recorded[i] = record_simulation(scenario, seeds[i], h);
        if (i == 0) clf.close(clf_path);
      },
      [&](std::size_t i, std::size_t v) {
        TrackInput input = simulation_input(scenario, slots.recorded[i], map);
        input.externals = &external_run.externals;
        slots.tracks[i][v] = track_variant(result.variants[v], input);
      },
      [&](std::size_t i) { finish_seed(i, slots, scenario, dir.path(), grid, bag.get(), result); });
  if (bag) bag->close();
  drop_failed_variants(seeds, slots.failures, result);
  result.wall_s = ms_since(t_start) / 1000.0;
  conclude(scenario, options, dir, result);
  return result;
}

}  // namespace hallway::harness
