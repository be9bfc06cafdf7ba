// The commands of `hallway` behind the parser of cli.cpp: each takes the option texts CLI11
// collected, checks them (option_values.h) and runs. Exit codes as in cli.h.
#pragma once

#include <string>
#include <vector>

namespace hallway::harness {

// What the options of every subcommand collect, as text: option_values.h checks each value with
// hallway's messages once the command is known.
struct CommandTexts {
  std::vector<std::string> positional;
  std::string out, seed, seeds, variants, jobs, world, width, resolution, expect, matchers, repeat, history,
      oracle_queries, lengths, beams, drive_m, scenario, scans, oracle_scans, linear_window_m, angular_window_deg,
      shard, figure, junit, per_query, external_timeout_s, external_startup_timeout_s, external_protocol, conditions,
      twin;
  std::vector<std::string> sets, externals;
  bool no_figures = false, skip_bad_lines = false, unknown_start = false, write_bag = false;
  // replay's faults
  std::string every, beam_dropout, range_max, odometry_bias, start_offset, fault_seed;
  std::string odometry_reverse, odometry_freeze, odometry_jump;
  // replay --bag
  std::string bag, scan_topic, odom_topic, odom_frame, base_frame, odom_sample;
  // replay --bag --map (no reference)
  std::string map, start;
};

// Runs the command `path` ("run"; "bench", "keyframes"; ...). Throws UsageError and the errors of
// the command (config::ConfigError, LogError, IoError), which run_cli turns into exit codes.
int run_command(const std::vector<std::string>& path, const CommandTexts& texts);

}  // namespace hallway::harness
