// The loop of the design: pull readings from a source, give every variant the same scans with the
// odometry at that scan, time each update, and record everything for scoring.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "harness/run_record.h"
#include "harness/scenario.h"
#include "localizer/likelihood_field.h"
#include "localizer/localizer.h"
#include "localizer/variants.h"
#include "sim/simulation.h"

namespace hallway::harness {

struct RunHooks {
  std::function<void(const sim::Reading&)> on_reading;  // e.g. the sensors.clf writer
  std::function<void(const std::string&)> on_progress;  // a progress line, now and then
};

using LocalizerSet = std::vector<std::unique_ptr<localizer::Localizer>>;

// The map of a run as the variants see it: the likelihood field and, for recovery (and a start
// without a pose), the whole-map search (null: none). Both outlive the run.
struct RunMap {
  const localizer::LikelihoodField& field;
  const localizer::GlobalLocalizer* global = nullptr;
};

// The whole-map search of a map for the variants' recovery, or null when recovery is off or the
// map's search tables would exceed their limit (then a warning on stderr says so).
std::unique_ptr<localizer::GlobalLocalizer> make_recovery_search(const localizer::OccupancyGrid& grid,
                                                                 const localizer::LocalizerConfig& config);

// The named variants on one map, each reset to T_map_base at odometry pose `odom` (or, with
// run.unknown_start, without a pose); adds one empty track per variant to run.
LocalizerSet start_variants(const std::vector<std::string>& variants, const localizer::LocalizerConfig& config,
                            const RunMap& map, const localizer::Pose2& T_map_base, const localizer::Pose2& odom,
                            RunRecord& run);

// One scan to every variant (the same readings for all): times update() and records the estimate
// and its matching rate on the field in run.variants[v].
void feed_scan(LocalizerSet& localizers, const localizer::LaserScan& scan, const localizer::Pose2& odom,
               const localizer::LikelihoodField& field, RunRecord& run);

// Runs the scenario's simulation with one seed and the given variants on the given map.
RunRecord run_simulation(const Scenario& scenario, std::uint64_t seed, const std::vector<std::string>& variants,
                         const RunMap& map, const RunHooks& hooks = {});

}  // namespace hallway::harness
