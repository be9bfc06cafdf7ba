// The loop of the design: pull readings from a source, give every variant the same scans with the
// odometry at that scan, time each update, and record everything for scoring.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/formats/staged_dir.h"
#include "harness/run/external_localizer.h"
#include "harness/run/run_record.h"
#include "localizer/likelihood_field.h"
#include "localizer/localizer.h"
#include "localizer/variants.h"
#include "sim/simulation.h"

namespace hallway::harness {

struct RunHooks {
  std::function<void(const sim::Reading&)> on_reading;  // e.g. the sensors.clf writer
  std::function<void(const std::string&)> on_progress;  // a progress line, now and then
};

// The map of a run as the variants see it: the likelihood field and, for recovery (and a start
// without a pose), the whole-map search (null: none). Both outlive the run and are shared, read
// only, by variants running on several threads.
struct RunMap {
  const localizer::LikelihoodField& field;
  const localizer::GlobalLocalizer* global = nullptr;
};

// The whole-map search of a map for the variants' recovery, or null when recovery is off or the
// map's search tables would exceed their limit (then a warning on stderr says so).
std::unique_ptr<localizer::GlobalLocalizer> make_recovery_search(const localizer::OccupancyGrid& grid,
                                                                 const localizer::LocalizerConfig& config);

// Where a variant starts and what it is fed: the scans of a source with the odometry at each
// (run.odometry), read through scan_at(i).
struct TrackInput {
  const localizer::LocalizerConfig& config;
  RunMap map;
  localizer::Pose2 T_map_base;  // the start pose (unused with unknown_start)
  localizer::Pose2 odom;        // the odometry at the start
  bool unknown_start = false;
  const std::vector<localizer::Pose2>& odometry;  // per scan
  std::function<const localizer::LaserScan&(std::size_t)> scan_at;
  const ExternalLocalizers* externals = nullptr;  // --external variants, by name (null: none)
};

// One variant over every scan: reset (or reset_unknown), then per scan update() timed alone (wall
// clock around the call; for an external localizer the round trip to its answer) and the
// estimate's matching rate on the field, measured the same way for every variant. An external
// localizer that fails returns its track so far with `failure` set.
VariantTrack track_variant(const std::string& name, const TrackInput& input);

// The --external localizers of one source with the map they read (map_server files in a scratch
// folder that lives, and is removed, with this object; none without externals).
struct ExternalRun {
  ExternalRun(const std::vector<ExternalSpec>& specs, const ExternalSettings& settings,
              const localizer::OccupancyGrid& grid);
  ExternalRun(const ExternalRun&) = delete;
  ExternalRun& operator=(const ExternalRun&) = delete;
  std::optional<ScratchDir> scratch;
  ExternalLocalizers externals;
};

// Removes the failed tracks (external localizers) from run.variants; returns name -> why.
std::map<std::string, std::string> take_failures(RunRecord& run);

// Every variant over the same scans, `jobs` at a time; the tracks are appended to run.variants in
// the order of `variants`, whatever jobs is.
void track_variants(const std::vector<std::string>& variants, const TrackInput& input, int jobs, RunRecord& run);

}  // namespace hallway::harness
