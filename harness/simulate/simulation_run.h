// A scenario's simulation as a source of the run loop (run/run_loop.h): the readings of one seed
// recorded for the variants, and the run of the variants over them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/run/run_loop.h"
#include "harness/run/run_record.h"
#include "harness/simulate/scenario.h"
#include "localizer/laser_scan.h"

namespace hallway::harness {

// A simulation's readings kept for the variants: the run's truth, odometry and stamps per scan, and
// the scans themselves.
struct RecordedSimulation {
  RunRecord run;  // no variants yet
  std::vector<localizer::LaserScan> scans;
};
RecordedSimulation record_simulation(const Scenario& scenario, std::uint64_t seed, const RunHooks& hooks = {});

// The TrackInput of a recorded simulation (the variants start at the scenario's start pose).
TrackInput simulation_input(const Scenario& scenario, const RecordedSimulation& recorded, const RunMap& map);

// Runs the scenario's simulation with one seed and the given variants on the given map.
RunRecord run_simulation(const Scenario& scenario, std::uint64_t seed, const std::vector<std::string>& variants,
                         const RunMap& map, const RunHooks& hooks = {}, int jobs = 1);

}  // namespace hallway::harness
