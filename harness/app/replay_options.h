// The options of `hallway replay` beyond the localizer's, parsed and range-checked: the faults
// (harness/replay/log_faults.h: --every, --beam-dropout, --range-max, --odometry-bias,
// --start-offset, --odometry-reverse, --odometry-freeze, --odometry-jump and --fault-seed) and the
// ROS bag source (--bag and its topics and frames), and a bag's replay without a reference (--map,
// --start). A bad value is a UsageError naming the option.
#pragma once

#include <string>
#include <vector>

#include "harness/app/cli_commands.h"
#include "harness/replay/log_faults.h"
#include "harness/replay/replay.h"

namespace hallway::harness {

LogFaults parse_faults(const CommandTexts& a);

// --bag, --scan-topic, --odom-topic, --odom-frame, --base-frame and --odom-sample into
// options.bag and options.bag_reader; folders are the replay's DATASET_DIRs (one with --bag).
void set_bag_source(const CommandTexts& a, const std::vector<std::string>& folders, ReplayOptions& options);

// --map and --start into options.map_yaml and options.start: with --bag and no DATASET_DIR, and
// exactly one of --start and --unknown-start.
void set_map_source(const CommandTexts& a, ReplayOptions& options);

}  // namespace hallway::harness
