#include "harness/run_loop.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace hallway::harness {

using Clock = std::chrono::steady_clock;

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

LocalizerSet start_variants(const std::vector<std::string>& variants, const localizer::LocalizerConfig& config,
                            const RunMap& map, const localizer::Pose2& T_map_base, const localizer::Pose2& odom,
                            RunRecord& run) {
  LocalizerSet localizers;
  for (const auto& name : variants) {
    localizers.push_back(localizer::make_localizer(name, config, map.field, map.global));
    if (run.unknown_start)
      localizers.back()->reset_unknown(odom);
    else
      localizers.back()->reset(T_map_base, odom);
    run.variants.push_back({name, {}});
  }
  return localizers;
}

void feed_scan(LocalizerSet& localizers, const localizer::LaserScan& scan, const localizer::Pose2& odom,
               const localizer::LikelihoodField& field, RunRecord& run) {
  for (std::size_t v = 0; v < localizers.size(); ++v) {
    const auto u0 = Clock::now();
    ScanRecord rec;
    rec.estimate = localizers[v]->update(scan, odom);
    rec.ms = std::chrono::duration<double, std::milli>(Clock::now() - u0).count();
    rec.matching_rate = localizer::matching_rate(field, scan, rec.estimate.pose);
    run.variants[v].scans.push_back(rec);
  }
}

RunRecord run_simulation(const Scenario& scenario, std::uint64_t seed, const std::vector<std::string>& variants,
                         const RunMap& map, const RunHooks& hooks) {
  const auto t_start = Clock::now();
  const localizer::LikelihoodField& field = map.field;
  RunRecord run;
  run.seed = seed;
  run.unknown_start = scenario.unknown_start;
  for (const sim::Kidnap& k : scenario.sim.kidnaps) run.kidnap_times_s.push_back(k.at_s);
  sim::Simulation simulation(scenario.world, scenario.sim, seed);
  LocalizerSet localizers = start_variants(variants, scenario.localizer, map, scenario.sim.start, {}, run);
  double source_s = 0.0;
  auto last_progress = Clock::now();
  sim::Reading reading;
  while (true) {
    const auto t0 = Clock::now();
    const bool more = simulation.next(reading);
    source_s += std::chrono::duration<double>(Clock::now() - t0).count();
    if (!more) break;
    if (hooks.on_reading) hooks.on_reading(reading);
    if (reading.kind != sim::Reading::Kind::kScan) continue;
    run.stamps_s.push_back(reading.stamp_s);
    run.truth.push_back(reading.truth);
    run.odometry.push_back(reading.odom);
    feed_scan(localizers, *reading.scan, reading.odom, field, run);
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
  run.source_wall_time_s = source_s;
  run.wall_time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return run;
}

}  // namespace hallway::harness
