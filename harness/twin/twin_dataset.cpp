#include "harness/twin/twin_dataset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "harness/formats/carmen_log.h"
#include "harness/formats/staged_dir.h"
#include "harness/simulate/simulation_run.h"

namespace hallway::harness {
namespace {

// A real stamp's simulated scan: the nearest in time, none when it is over a second away (the
// real log went on past the twin's route).
std::optional<std::size_t> nearest_scan(const std::vector<double>& stamps, double t) {
  if (stamps.empty()) return std::nullopt;
  const auto it = std::lower_bound(stamps.begin(), stamps.end(), t);
  std::size_t i = std::size_t(it - stamps.begin());
  if (i == stamps.size() || (i > 0 && t - stamps[i - 1] < stamps[i] - t)) --i;
  if (std::abs(stamps[i] - t) > 1.0) return std::nullopt;
  return i;
}

std::string keyframe_line(double stamp, std::size_t index, const localizer::Pose2& p) {
  char line[256];
  std::snprintf(line, sizeof line, "%.6f %zu %.6f %.6f %.6f %.6f %.6f %.6f\n", stamp, index, p.x, p.y, p.theta, p.x,
                p.y, p.theta);
  return line;
}

}  // namespace

TwinDatasetInfo write_twin_dataset(const Scenario& twin, const Dataset& real, double t0_stamp_s, std::uint64_t seed,
                                   const std::filesystem::path& folder) {
  const RecordedSimulation sim = record_simulation(twin, seed);
  const RunRecord& run = sim.run;
  TwinDatasetInfo info;
  info.scans = sim.scans.size();
  info.sim_wall_s = run.source_wall_time_s;
  info.route_finished = run.route_finished;
  std::string clf = "# hallway twin of " + real.name + ", seed " + std::to_string(seed) +
                    ": ROBOTLASER1 per scan, robot pose = the simulated odometry\n";
  for (std::size_t i = 0; i < sim.scans.size(); ++i) write_carmen_robotlaser1_line(clf, sim.scans[i], run.odometry[i]);
  std::string keyframes = "# the real keyframes carried to the twin's nearest scans; poses are the simulated truth\n";
  std::optional<std::size_t> last;
  for (const Keyframe& k : real.keyframes) {
    const auto i = nearest_scan(run.stamps_s, k.stamp_s - t0_stamp_s);
    if (!i || (last && *i <= *last)) continue;
    keyframes += keyframe_line(run.stamps_s[*i], *i, run.truth[*i]);
    last = i;
    ++info.keyframes;
  }
  std::vector<Relation> relations;
  for (const Relation& r : real.relations) {
    const auto a = nearest_scan(run.stamps_s, r.from_stamp_s - t0_stamp_s);
    const auto b = nearest_scan(run.stamps_s, r.to_stamp_s - t0_stamp_s);
    if (!a || !b || *a == *b) continue;
    relations.push_back({*a, *b, localizer::between(run.truth[*a], run.truth[*b]), run.stamps_s[*a], run.stamps_s[*b]});
  }
  info.relations = relations.size();
  std::filesystem::create_directories(folder);
  write_text_file(folder / (real.name + ".clf"), clf);
  write_text_file(folder / (real.name + ".keyframes.txt"), keyframes);
  write_text_file(folder / (real.name + ".relations"), relations_text(relations));
  return info;
}

}  // namespace hallway::harness
