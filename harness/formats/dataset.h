// A real-log dataset folder (layout of ../shared/datasets/README.md): exactly one log, a CARMEN
// `*.clf` or a ROS 1 `*.bag` (read as ros_bag.h reads it by default: /scan, /odom, /tf_static), one
// benchmark relations file `*.relations` and one corrected-keyframes file `*.keyframes.txt`. The
// folder's name is the dataset's name.
//
// Relations and keyframes refer to scans by ipc_timestamp. The stamps are usually the same decimal
// strings as the FLASER stamps, so they are matched by exact equality of the parsed doubles.
// Failing that, a scan within the stamp's tolerance is taken if it is the only scan that close.
// The tolerance is half a unit of the stamp's last written digit (a stamp written with 5 decimals,
// as published relation files often are, is ±0.5e-5 s) or DatasetConfig::stamp_tolerance_s,
// whichever is larger. A stamp that matches no scan, or two, is an error naming its file and line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "harness/formats/carmen_log.h"
#include "localizer/pose2.h"

namespace hallway::harness {

// The pose of the robot at scan `to_scan` expressed in the frame of the robot at `from_scan`.
struct Relation {
  std::size_t from_scan = 0;  // 0-based scan index
  std::size_t to_scan = 0;
  localizer::Pose2 T_from_to;
  double from_stamp_s = 0.0;  // the scans' ipc stamps, for reports; the metric does not use them
  double to_stamp_s = 0.0;
};

// One line of a `.relations` file: "t1 t2 x y z roll pitch yaw"; z, roll and pitch are read and
// dropped (they are 0 in the benchmark's planar relations).
struct RelationLine {
  double stamp1_s = 0.0;
  double stamp2_s = 0.0;
  int stamp1_decimals = 6;  // decimals as written ("90.2396" has 4); sets the match tolerance
  int stamp2_decimals = 6;
  localizer::Pose2 T_1_2;  // the robot at stamp2 in the frame of the robot at stamp1
  std::size_t line = 0;    // 1-based
};

// One line of a `.keyframes.txt` file:
// "ipc_timestamp scan_index x y theta odom_x odom_y odom_theta".
struct Keyframe {
  double stamp_s = 0.0;
  int stamp_decimals = 6;         // decimals as written; sets the match tolerance
  std::size_t scan_index = 0;     // 0-based among the scans of the log
  localizer::Pose2 pose;          // the corrected pose, T_map_base in the reference's own frame
  localizer::Pose2 odom_columns;  // the file's odom columns; they repeat `pose` and are NOT the raw
                                  // odometry (take that from the log's scan at scan_index)
  std::size_t line = 0;           // 1-based
};

// The keyframe protocol's split of the keyframes file (replay/keyframe_map.h): the even-numbered
// keyframes build the map, the odd-numbered ones are held out and scored.
struct KeyframeSplit {
  std::vector<Keyframe> map;                  // keyframes 0, 2, 4, ...
  std::vector<Keyframe> held_out;             // keyframes 1, 3, 5, ...
  std::vector<std::size_t> held_out_numbers;  // their 0-based positions in the keyframes file
};

KeyframeSplit split_keyframes(const std::vector<Keyframe>& keyframes);

// Both readers skip blank lines and lines starting with '#', and throw LogError naming
// "path:line" for a line with the wrong number of fields or a field that is not a number.
std::vector<RelationLine> read_relations(const std::string& path);
// The same over text in memory, path naming it in messages (the fuzz targets).
std::vector<RelationLine> parse_relations(std::string_view text, const std::string& path);
// Relations in the `.relations` format, no header: "t1 t2 x y z roll pitch yaw" with the stamps
// from_stamp_s and to_stamp_s, z, roll and pitch 0, every field with 6 decimals.
std::string relations_text(const std::vector<Relation>& relations);
std::vector<Keyframe> read_keyframes(const std::string& path);
std::vector<Keyframe> parse_keyframes(std::string_view text, const std::string& path);

struct DatasetConfig {
  CarmenReaderConfig log;
  // Fallback when no scan stamp equals a reference stamp exactly. Must stay below half the
  // closest spacing of two scans (Intel has a pair 6 µs apart); default 1 µs.
  double stamp_tolerance_s = 1e-6;
  // A log that is not the folder's .clf (a ROS bag of the same recording, load_dataset_with_log):
  // its scans need not be in the .clf's order, so a keyframe's scan_index (the .clf's order) is
  // replaced by the index of the scan its stamp matches instead of being checked against it, and
  // the keyframes need not follow the log's order (one per scan).
  bool keyframe_index_from_stamp = false;
};

struct Dataset {
  std::string name;  // the folder's name, e.g. "aces"
  std::string folder;
  std::string log_path;
  std::string relations_path;
  std::string keyframes_path;
  CarmenLog log;
  std::vector<Relation> relations;  // file order, scan indices resolved
  std::vector<Keyframe> keyframes;  // file order; scan_index checked against the stamp
};

// Loads a dataset folder. Throws LogError naming the folder if it is missing or does not hold
// exactly one file of each kind (one log: a .clf, or a .bag when there is no .clf), and naming file:line for a
// malformed line, a stamp that matches no scan, or a keyframe whose scan_index disagrees with the scan its stamp
// matches.
Dataset load_dataset(const std::string& folder, const DatasetConfig& config = {});
// A dataset folder's reference (its *.relations and *.keyframes.txt) for a log read elsewhere (a
// ROS bag of the same recording, formats/ros_bag.h): the folder's .clf, if any, is not read.
// log_path names the log in messages and reports. Keyframes are matched by stamp alone
// (DatasetConfig::keyframe_index_from_stamp is set).
Dataset load_dataset_with_log(const std::string& folder, CarmenLog log, const std::string& log_path,
                              DatasetConfig config = {});
// load_dataset's checks once the files are read: d holds its paths and log; the relations are
// matched to the log's scans and the keyframes checked against them (LogError naming file:line).
void resolve_dataset(Dataset& d, const std::vector<RelationLine>& relations, std::vector<Keyframe> keyframes,
                     const DatasetConfig& config = {});

}  // namespace hallway::harness
