// Trajectory and map files of the results folder: TUM trajectories ("t x y z qx qy qz qw", z = 0,
// yaw as a quaternion about z), the localizer's map as a map_server pair (map.pgm + map.yaml), and
// the per-scan table (per_scan.csv) that figures are redrawn from.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness/formats/dataset.h"
#include "localizer/occupancy_grid.h"
#include "localizer/pose2.h"

namespace hallway::harness {

// Rows sorted by stamp, stably (equal stamps keep their order), since TUM readers expect stamps
// in increasing order; a log whose stamps step back (Intel) is replayed in file order, so its
// poses come in that order. One stamp per pose (std::invalid_argument otherwise).
std::string tum_text(const std::vector<double>& stamps_s, const std::vector<localizer::Pose2>& poses);
// Throws std::runtime_error naming the file and line on a malformed line (not 8 fields, or a field
// that is not wholly a finite number).
void read_tum(const std::filesystem::path& path, std::vector<double>& stamps_s, std::vector<localizer::Pose2>& poses);

// map.pgm (P5, row 0 at the top, 0 occupied, 254 free, 205 unknown) and map.yaml beside it.
void write_map(const std::filesystem::path& dir, const localizer::OccupancyGrid& grid);

// The per-variant columns of per_scan.csv, in order (written by run/run_files.h per_scan_csv, read
// back by read_per_scan for the figures).
// state is tracking, rejected or lost (localizer/tracking.h).
inline constexpr const char* kPerScanVariantColumns[] = {
    "x", "y", "theta", "matching_rate", "long_straight", "env_measure", "env_distance", "state"};
inline constexpr std::size_t kPerScanVariantFields = sizeof(kPerScanVariantColumns) / sizeof(kPerScanVariantColumns[0]);

// per_scan.csv read back (by the figures), column by column against kPerScanVariantColumns: the
// header must be index,stamp_s and each variant's columns in that order; every cell the reader uses
// must be a number. Throws std::runtime_error naming the file, line and column.
struct PerScan {
  std::vector<std::size_t> index;  // the first column: the source's scan index
  std::vector<std::string> variants;
  std::map<std::string, std::vector<localizer::Pose2>> poses;
  std::map<std::string, std::vector<std::uint8_t>> long_straight;
  std::map<std::string, std::vector<std::uint8_t>> lost;  // state "lost" (before a first fix too)
};
PerScan read_per_scan(const std::filesystem::path& path);

// keyframes.csv of a replay: every keyframe in file order, "keyframe,scan_index,stamp_s,x,y,theta,use"
// with use = map (even keyframe numbers, they built the map) or score (odd, held out).
std::string keyframes_csv(const std::vector<Keyframe>& keyframes);
// Reads it back (Keyframe::line = the CSV line); throws std::runtime_error naming file and line.
std::vector<Keyframe> read_keyframes_csv(const std::filesystem::path& path);

}  // namespace hallway::harness
