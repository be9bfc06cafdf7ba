#include "harness/simulate/simulation_run.h"

#include <chrono>
#include <cstdio>

#include "harness/run/stopwatch.h"

namespace hallway::harness {

RecordedSimulation record_simulation(const Scenario& scenario, std::uint64_t seed, const RunHooks& hooks) {
  const auto t_start = Clock::now();
  RecordedSimulation rec;
  RunRecord& run = rec.run;
  run.seed = seed;
  run.unknown_start = scenario.unknown_start;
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
      const auto& trajectory = scenario.sim.trajectory;
      if (trajectory.empty())
        std::snprintf(line, sizeof line, "%s seed %llu: t = %.1f s simulated, %zu scans, %zu/%zu waypoints",
                      scenario.name.c_str(), static_cast<unsigned long long>(seed), reading.stamp_s,
                      run.stamps_s.size(), simulation.waypoints_reached(), scenario.sim.waypoints.size());
      else
        std::snprintf(line, sizeof line, "%s seed %llu: t = %.1f of the trajectory's %.1f s simulated, %zu scans",
                      scenario.name.c_str(), static_cast<unsigned long long>(seed), reading.stamp_s,
                      trajectory.back().t_s, run.stamps_s.size());
      hooks.on_progress(line);
    }
  }
  run.sim_time_s = simulation.time_s();
  run.route_finished = simulation.route_finished();
  run.ended_by = sim::run_end_name(simulation.end());
  // Only the kidnaps that happened are events: a run that ended first did not meet the others.
  for (std::size_t k = 0; k < simulation.kidnaps_done(); ++k)
    run.kidnap_times_s.push_back(scenario.sim.kidnaps[k].at_s);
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
