// `hallway replay DATASET_DIR`: a recorded CARMEN log as the source of the design's loop, scored on
// the corrected keyframes and the benchmark relations (docs/replay.md "Protocol for real logs").
//
// 1. Map: log-odds occupancy from the scans of the even-numbered keyframes at their corrected
//    poses (keyframe_map.h), the likelihood field of the localizer config on it.
// 2. Replay: every scan of the log in file order from the first keyframe's scan on, each with the
//    odometry of its own line; every variant starts at the first keyframe's corrected pose and
//    sees the same readings. The replay runs in the keyframes' map frame.
//    With faults (log_faults.h), the replay reads the faulted log; the map is the clean log's.
// 3. Score (replay_metrics.h): APE at the odd-numbered (held-out) keyframes, eq 13 against csm,
//    the relation metric over the relations inside the replay, time per pose, matching rate.
//    With --every N, a keyframe whose scan was dropped is not scored, and a relation is scored
//    only when both its scans were replayed.
// 4. Write <out>/<dataset>/ through a StagedDir (a failed replay writes nothing).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "harness/eval/replay_metrics.h"
#include "harness/formats/carmen_log.h"
#include "harness/formats/ros_bag.h"
#include "harness/replay/keyframe_map.h"
#include "harness/replay/log_faults.h"
#include "harness/replay/replay_report.h"
#include "harness/run/run_loop.h"
#include "harness/run/run_record.h"
#include "localizer/likelihood_field.h"
#include "localizer/variants.h"

namespace hallway::harness {

struct ReplayOptions {
  std::filesystem::path out = "results";
  std::vector<std::string> variants;  // empty: every variant of localizer::variant_names()
  bool figures = true;
  bool skip_bad_lines = false;  // skip malformed log lines (counted in metrics.json)
  // --bag FILE.bag: the log is this ROS 1 bag (formats/ros_bag.h), read with `bag_reader`; the
  // dataset folder gives only the reference (keyframes and relations). Empty: the folder's .clf.
  std::string bag;
  BagReaderConfig bag_reader;
  // --map MAP.yaml (with --bag, no dataset folder): a replay without a reference, against this
  // map_server map, from `start` (--start) or without a pose (--unknown-start). It scores what
  // needs no truth: time per pose, matching rate, tracking health, agreement between variants.
  std::string map_yaml;
  localizer::Pose2 start;
  KeyframeMapConfig map;                 // resolution 0.05 m by default (--resolution)
  localizer::LocalizerConfig localizer;  // the defaults of localizer::LocalizerConfig, or --set
  LogFaults faults;                      // none by default; applied to the replayed scans, not the map
  ReplayExpectations expect;             // --expect FILE.yaml
  bool unknown_start = false;            // --unknown-start: no start pose, scored from the first fix
  std::function<void(const std::string&)> progress;
  int jobs = 1;  // --jobs: variants replayed at a time
  // --external NAME=COMMAND: more variants, each a child process, after the others.
  std::vector<ExternalSpec> externals;
  ExternalSettings external;  // --external-protocol, --external-timeout-s, --external-startup-timeout-s
  bool write_bag = false;     // --write-bag: the replayed readings and the tracks as replay.bag (run/run_bag.h)
};

// Where a replay starts: the scan of the first keyframe and its corrected pose.
struct ReplayStart {
  std::size_t scan = 0;
  localizer::Pose2 T_map_base;
};

// The log as a source: scans start.scan .. end in file order, each with the odometry of its line
// (a scan without odometry repeats the previous one's). Every variant sees the same readings.
// unknown_start: the variants begin without a pose (--unknown-start) and are scored from their
// first whole-map fix on. `jobs` variants run at a time (the tracks come out in `variants` order).
// externals: the --external variants among `variants` (null: none).
RunRecord replay_log(const CarmenLog& log, const ReplayStart& start, const std::vector<std::string>& variants,
                     const localizer::LocalizerConfig& config, const RunMap& map, bool unknown_start = false,
                     const std::function<void(const std::string&)>& progress = {}, int jobs = 1,
                     const ExternalLocalizers* externals = nullptr);

// Loads the dataset folder (LogError naming file and line on bad input), replays, scores and writes
// <out>/<name>/ whole, or nothing when it throws. With options.map_yaml, folder is unused: the bag
// is replayed without a reference and <name> is the bag's file name without `.bag`.
ReplayResult run_replay(const std::string& folder, const ReplayOptions& options);

}  // namespace hallway::harness
