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
  VariantTrack track{name, {}, {}, 0.0};
  track.scans.reserve(input.odometry.size());
  try {
    const auto t_start = Clock::now();
    if (input.unknown_start)
      localizer->reset_unknown(input.odom);
    else
      localizer->reset(input.T_map_base, input.odom);
    track.startup_wall_s = ms_since(t_start) / 1000.0;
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

ExternalRun::ExternalRun(const std::vector<ExternalSpec>& specs, const ExternalSettings& settings,
                         const localizer::OccupancyGrid& grid)
    : externals{specs, settings, {}} {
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

}  // namespace hallway::harness
