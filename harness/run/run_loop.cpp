#include "harness/run/run_loop.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "harness/formats/trajectory_io.h"
#include "harness/run/parallel.h"
#include "harness/run/stopwatch.h"

namespace hallway::harness {

std::unique_ptr<localizer::GlobalLocalizer> make_recovery_search(const localizer::OccupancyGrid& grid,
                                                                 const localizer::LocalizerConfig& config) {
  if (!config.recovery.enabled) return nullptr;
  try {
    return std::make_unique<localizer::GlobalLocalizer>(grid, config.field, config.csm, config.global);
  } catch (const std::invalid_argument& e) {
    // A map too large for the search tables still runs; its variants just cannot recover.
    std::fprintf(stderr, "hallway: recovery off for this map: %s\n", e.what());
    return nullptr;
  }
}

VariantTrack track_variant(const std::string& name, const TrackInput& input) {
  const ExternalSpec* external = input.externals ? input.externals->find(name) : nullptr;
  const std::unique_ptr<localizer::Localizer> localizer =
      external ? std::make_unique<ExternalLocalizer>(*external, *input.externals)
               : localizer::make_localizer(name, input.config, input.map.field, input.map.global);
  VariantTrack track{name, {}, {}};
  track.scans.reserve(input.odometry.size());
  try {
    if (input.unknown_start)
      localizer->reset_unknown(input.odom);
    else
      localizer->reset(input.T_map_base, input.odom);
    for (std::size_t i = 0; i < input.odometry.size(); ++i) {
      const localizer::LaserScan& scan = input.scan_at(i);
      const auto t0 = Clock::now();
      ScanRecord rec;
      rec.estimate = localizer->update(scan, input.odometry[i]);
      rec.ms = ms_since(t0);
      rec.matching_rate = localizer::matching_rate(input.map.field, scan, rec.estimate.pose);
      track.scans.push_back(rec);
    }
    if (external) static_cast<ExternalLocalizer&>(*localizer).finish();
  } catch (const ExternalFailure& e) {
    track.failure = e.what();
  }
  return track;
}

ExternalRun::ExternalRun(const std::vector<ExternalSpec>& specs, double timeout_s, const localizer::OccupancyGrid& grid)
    : externals{specs, timeout_s, {}} {
  if (specs.empty()) return;
  scratch.emplace("hallway-external");
  write_map(scratch->path(), grid);
  externals.map_yaml = scratch->path() / "map.yaml";
}

std::map<std::string, std::string> take_failures(RunRecord& run) {
  std::map<std::string, std::string> failures;
  std::vector<VariantTrack> kept;
  for (auto& t : run.variants) {
    if (t.failure.empty())
      kept.push_back(std::move(t));
    else
      failures[t.name] = t.failure;
  }
  run.variants = std::move(kept);
  return failures;
}

void track_variants(const std::vector<std::string>& variants, const TrackInput& input, int jobs, RunRecord& run) {
  std::vector<VariantTrack> tracks(variants.size());
  run_indexed(variants.size(), jobs, [&](std::size_t v) { tracks[v] = track_variant(variants[v], input); });
  for (auto& t : tracks) run.variants.push_back(std::move(t));
}

RecordedSimulation record_simulation(const Scenario& scenario, std::uint64_t seed, const RunHooks& hooks) {
  const auto t_start = Clock::now();
  RecordedSimulation rec;
  RunRecord& run = rec.run;
  run.seed = seed;
  run.unknown_start = scenario.unknown_start;
  for (const sim::Kidnap& k : scenario.sim.kidnaps) run.kidnap_times_s.push_back(k.at_s);
  sim::Simulation simulation(scenario.world, scenario.sim, seed);
  auto last_progress = Clock::now();
  sim::Reading reading;
  double source_ms = 0.0;  // simulation.next() alone: the simulator's cost, not the recording's or the hooks'
  while (true) {
    const auto t0 = Clock::now();
    const bool more = simulation.next(reading);
    source_ms += ms_since(t0);
    if (!more) break;
    if (hooks.on_reading) hooks.on_reading(reading);
    if (reading.kind != sim::Reading::Kind::kScan) continue;
    run.stamps_s.push_back(reading.stamp_s);
    run.truth.push_back(reading.truth);
    run.odometry.push_back(reading.odom);
    rec.scans.push_back(std::move(*reading.scan));
    if (hooks.on_progress && Clock::now() - last_progress > std::chrono::seconds(5)) {
      last_progress = Clock::now();
      char line[200];
      std::snprintf(line, sizeof line, "%s seed %llu: t = %.1f s simulated, %zu scans, %zu/%zu waypoints",
                    scenario.name.c_str(), static_cast<unsigned long long>(seed), reading.stamp_s, run.stamps_s.size(),
                    simulation.waypoints_reached(), scenario.sim.waypoints.size());
      hooks.on_progress(line);
    }
  }
  run.sim_time_s = simulation.time_s();
  run.route_finished = simulation.route_finished() && simulation.time_s() < scenario.sim.max_duration_s;
  run.waypoints_reached = simulation.waypoints_reached();
  run.waypoint_count = scenario.sim.waypoints.size();
  run.source_wall_time_s = source_ms / 1000.0;
  run.wall_time_s = ms_since(t_start) / 1000.0;
  return rec;
}

TrackInput simulation_input(const Scenario& scenario, const RecordedSimulation& recorded, const RunMap& map) {
  return {scenario.localizer,
          map,
          scenario.sim.start,
          {},
          scenario.unknown_start,
          recorded.run.odometry,
          [&recorded](std::size_t i) -> const localizer::LaserScan& { return recorded.scans[i]; }};
}

RunRecord run_simulation(const Scenario& scenario, std::uint64_t seed, const std::vector<std::string>& variants,
                         const RunMap& map, const RunHooks& hooks, int jobs) {
  const auto t_start = Clock::now();
  RecordedSimulation recorded = record_simulation(scenario, seed, hooks);
  track_variants(variants, simulation_input(scenario, recorded, map), jobs, recorded.run);
  recorded.run.wall_time_s = ms_since(t_start) / 1000.0;
  return std::move(recorded.run);
}

}  // namespace hallway::harness
