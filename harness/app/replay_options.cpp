#include "harness/app/replay_options.h"

#include <sstream>
#include <string>
#include <vector>

#include "config/config_error.h"
#include "config/option_values.h"
#include "localizer/pose2.h"

namespace hallway::harness {
namespace {

// The comma-separated fields of an option's value, exactly `count` of them.
std::vector<std::string> option_fields(const std::string& option, const std::string& text, std::size_t count,
                                       const std::string& form) {
  std::vector<std::string> parts;
  std::stringstream s(text);
  for (std::string p; std::getline(s, p, ',');) parts.push_back(p);
  if (!text.empty() && text.back() == ',') parts.push_back("");
  if (parts.size() != count)
    throw config::UsageError("option " + option + ": expected " + form + ", got '" + text + "'");
  return parts;
}

// "DX,DY,DTHETA_DEG" from fields[first]: metres, metres, degrees.
localizer::Pose2 parse_step(const std::string& option, const std::vector<std::string>& fields, std::size_t first) {
  return {config::parse_number(option, fields[first], -100.0, 100.0),
          config::parse_number(option, fields[first + 1], -100.0, 100.0),
          localizer::deg_to_rad(config::parse_number(option, fields[first + 2], -180.0, 180.0))};
}

// "DX,DY,DTHETA_DEG" of --start-offset: metres, metres, degrees.
localizer::Pose2 parse_offset(const std::string& text) {
  return parse_step("--start-offset",
                    option_fields("--start-offset", text, 3, "DX,DY,DTHETA_DEG (metres, metres, degrees)"), 0);
}

// "T0,T1" of --odometry-reverse and --odometry-freeze: seconds from the log's first scan, T0 < T1.
LogFaults::Window parse_window(const std::string& option, const std::string& text) {
  const auto f = option_fields(option, text, 2, "T0,T1 (seconds from the log's first scan, 0 <= T0 < T1)");
  LogFaults::Window w{config::parse_number(option, f[0], 0.0, 1e7), config::parse_number(option, f[1], 0.0, 1e7)};
  if (!(w.t1_s > w.t0_s)) throw config::UsageError("option " + option + ": expected T0 < T1, got '" + text + "'");
  return w;
}

// "T,DX,DY,DTHETA_DEG" of --odometry-jump.
LogFaults::Jump parse_jump(const std::string& text) {
  const auto f = option_fields("--odometry-jump", text, 4,
                               "T,DX,DY,DTHETA_DEG (seconds from the log's first scan, metres, metres, degrees)");
  return {true, config::parse_number("--odometry-jump", f[0], 0.0, 1e7), parse_step("--odometry-jump", f, 1)};
}

}  // namespace

// The fault options of hallway replay (log_faults.h), each range-checked.
LogFaults parse_faults(const CommandTexts& a) {
  LogFaults f;
  if (!a.fault_seed.empty())
    f.fault_seed = std::uint64_t(config::parse_whole_number("--fault-seed", a.fault_seed, 0, 2147483647));
  if (!a.every.empty()) f.every = std::size_t(config::parse_whole_number("--every", a.every, 1, 1000));
  if (!a.beam_dropout.empty()) {
    f.beam_dropout = config::parse_number("--beam-dropout", a.beam_dropout, 0.0, 1.0);
    if (f.beam_dropout >= 1.0)
      throw config::UsageError("option --beam-dropout: expected a number in [0, 1), got '" + a.beam_dropout + "'");
  }
  if (!a.range_max.empty()) {
    f.range_max_m = config::parse_number("--range-max", a.range_max, 0.0, 1000.0);
    if (f.range_max_m <= 0.0)
      throw config::UsageError("option --range-max: expected a number in (0, 1000], got '" + a.range_max + "'");
  }
  if (!a.odometry_bias.empty()) f.odometry_bias = config::parse_number("--odometry-bias", a.odometry_bias, -0.5, 0.5);
  if (!a.start_offset.empty()) f.start_offset = parse_offset(a.start_offset);
  if (!a.odometry_reverse.empty()) f.odometry_reverse = parse_window("--odometry-reverse", a.odometry_reverse);
  if (!a.odometry_freeze.empty()) f.odometry_freeze = parse_window("--odometry-freeze", a.odometry_freeze);
  if (!a.odometry_jump.empty()) f.odometry_jump = parse_jump(a.odometry_jump);
  return f;
}

// --bag and its topic and frame options (replay.h ReplayOptions::bag).
void set_bag_source(const CommandTexts& a, const std::vector<std::string>& folders, ReplayOptions& options) {
  if (a.bag.empty()) {
    for (const auto& [name, value] : {std::pair{"--scan-topic", &a.scan_topic},
                                      {"--odom-topic", &a.odom_topic},
                                      {"--odom-frame", &a.odom_frame},
                                      {"--base-frame", &a.base_frame},
                                      {"--odom-sample", &a.odom_sample}})
      if (!value->empty()) throw config::UsageError(std::string(name) + " is an option of --bag; give --bag FILE.bag");
    return;
  }
  if (folders.size() != 1 && a.map.empty())
    throw config::UsageError(
        "--bag: give exactly one DATASET_DIR, the folder of the bag's reference (keyframes and "
        "relations)");
  if (a.skip_bad_lines) throw config::UsageError("--skip-bad-lines is for CARMEN logs; a bag has no lines");
  if (!a.odom_topic.empty() && !a.odom_frame.empty())
    throw config::UsageError("--odom-topic and --odom-frame: give one (a topic of nav_msgs/Odometry, or /tf)");
  options.bag = a.bag;
  if (!a.scan_topic.empty()) options.bag_reader.scan_topic = a.scan_topic;
  if (!a.odom_topic.empty()) options.bag_reader.odom_topic = a.odom_topic;
  options.bag_reader.odom_frame = a.odom_frame;
  options.bag_reader.base_frame = a.base_frame;
  if (!a.odom_sample.empty() && a.odom_sample != "latest" && a.odom_sample != "interpolate")
    throw config::UsageError("--odom-sample: '" + a.odom_sample + "'; expected latest or interpolate");
  if (a.odom_sample == "interpolate") options.bag_reader.odometry_sample = OdometrySample::kInterpolate;
}

// --map and --start: a bag replayed without a reference (replay.h ReplayOptions::map_yaml).
void set_map_source(const CommandTexts& a, ReplayOptions& options) {
  if (a.map.empty()) {
    if (!a.start.empty())
      throw config::UsageError("--start goes with --map (a replay of a dataset folder starts at its first keyframe)");
    return;
  }
  if (a.bag.empty())
    throw config::UsageError("--map: give --bag FILE.bag too (a CARMEN log replays from its dataset folder)");
  if (!a.positional.empty())
    throw config::UsageError("--map replays a bag without a reference: give --map or a DATASET_DIR, not both (got '" +
                             a.positional.front() + "')");
  if (!a.resolution.empty())
    throw config::UsageError("--resolution sets the cells of a keyframe map; the map of --map has its own");
  for (const std::string& set : a.sets)
    if (set.substr(0, set.find('=')) == "localizer.map_resolution_m")
      throw config::UsageError("option --set " + set +
                               ": localizer.map_resolution_m sets the cells of a keyframe map; the map of --map has "
                               "its own");
  if (a.start.empty() == !a.unknown_start)
    throw config::UsageError(
        "--map: give --start X,Y,THETA_DEG (the robot's pose at the bag's first scan, in the map's frame) or "
        "--unknown-start, one of them");
  options.map_yaml = a.map;
  if (a.start.empty()) return;
  const auto f = option_fields("--start", a.start, 3, "X,Y,THETA_DEG (metres, metres, degrees)");
  options.start = {config::parse_number("--start", f[0], -1e6, 1e6), config::parse_number("--start", f[1], -1e6, 1e6),
                   localizer::deg_to_rad(config::parse_number("--start", f[2], -360.0, 360.0))};
}

}  // namespace hallway::harness
