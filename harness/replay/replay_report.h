// metrics.json and report.md of a log replay (design: "Outputs of hallway replay"): the per-variant
// figures of eval/replay_metrics.h beside the paper's Tables 4 and 5 where the paper reports the
// dataset, in eval/report_writer.h's sections.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "harness/eval/bounds.h"
#include "harness/eval/replay_metrics.h"
#include "harness/formats/json.h"
#include "harness/replay/log_faults.h"
#include "harness/replay/odometry_consistency.h"
#include "harness/run/localizer_settings.h"

namespace hallway::harness {

struct ReplayResult {
  std::string dataset;  // the folder's name
  std::string log_path;
  std::string source = "carmen_log";  // metrics.json "source": carmen_log, or ros_bag (--bag)
  std::size_t log_scans = 0;
  std::size_t first_scan = 0;  // the first keyframe's scan, where the replay starts
  bool unknown_start = false;  // --unknown-start: the variants began without a pose
  std::size_t replayed_scans = 0;
  std::size_t skipped_lines = 0;    // malformed log lines skipped (--skip-bad-lines)
  std::size_t backward_stamps = 0;  // scans stamped before the previous one (CarmenLog)
  std::size_t repeated_stamps = 0;  // scans stamped the same as the previous one
  std::vector<std::string> skipped_messages;
  double no_return_m = 0.0;
  // false for a replay with --map: no keyframes, no relations; map_path names the map read.
  bool referenced = true;
  std::string map_path;
  std::size_t keyframes = 0;
  std::size_t map_keyframes = 0;
  std::size_t relations = 0;  // in the relations file
  double map_resolution_m = 0.05;
  int map_width = 0, map_height = 0;
  std::vector<std::string> variants;  // in run order
  LocalizerBlock localizer;           // the resolved settings (defaults, --resolution, --set)
  LogFaults faults;                   // the injected faults (none by default)
  OdometryConsistency odometry;       // the log's own odometry checked (odometry_consistency.h)
  ReplayScore score;
  std::string margin_note;
  std::vector<Check> checks;
  bool passed = true;
  std::vector<std::string> figures;
  double wall_s = 0.0;
  std::map<std::string, std::string> external_failures;  // external localizers that failed: variant -> why
};

Json replay_metrics_json(const ReplayResult& r);
std::string replay_report_markdown(const ReplayResult& r);

}  // namespace hallway::harness
