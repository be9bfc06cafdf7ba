// The loop of the design: pull readings from a source, give every variant the same scans with the
// odometry at that scan, time each update, and record everything for scoring.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "harness/run_record.h"
#include "harness/scenario.h"
#include "localizer/likelihood_field.h"
#include "sim/simulation.h"

namespace hallway::harness {

struct RunHooks {
  std::function<void(const sim::Reading&)> on_reading;   // e.g. the sensors.clf writer
  std::function<void(const std::string&)> on_progress;   // a progress line, now and then
};

// Runs the scenario's simulation with one seed and the given variants on the given map.
RunRecord run_simulation(const Scenario& scenario, std::uint64_t seed, const std::vector<std::string>& variants,
                         const localizer::LikelihoodField& field, const RunHooks& hooks = {});

}  // namespace hallway::harness
