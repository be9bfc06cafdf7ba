// The sweep's grid (harness/simulate/sweep.h): every combination of the --set values, each with
// its seeds, the tasks they make, and the grid and the tasks as a shard file holds them, read back
// strictly (whole numbers where a sweep writes them, no negative RMSE) for `hallway merge`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "harness/formats/json.h"
#include "harness/simulate/sweep.h"

namespace hallway::harness {

// A sweep (and a shard's grid) holds at most this many combinations and (combination, seed) tasks:
// more would only be a typo's, and a shard file is bounded before anything is allocated for it.
inline constexpr std::size_t kMaxSweepCombinations = 10000;
inline constexpr std::size_t kMaxSweepTasks = 100000;

// The sweep's grid: every combination of the axes' values (the first axis varying slowest), each
// with its seeds. Tasks are (combination, seed index) pairs in that order.
struct Grid {
  std::string scenario_name;
  std::string scenario_digest;  // FNV-1a of the scenario file's text: shards of another file do not merge
  std::vector<SweepAxis> axes;
  std::vector<std::string> variants;
  int seeds_option = 0;  // --seeds (0: the scenario's)
  std::vector<std::vector<std::string>> combinations;
  std::vector<std::uint64_t> first_seed;  // per combination
  std::vector<std::size_t> seed_count;    // per combination
  std::vector<std::pair<std::size_t, std::size_t>> tasks;
};

// What a task measured: per variant, the figures the sweep tabulates.
struct Cell {
  double rmse_translation_m = 0.0, rmse_rotation_deg = 0.0, long_straight_rate = 0.0;
};
using TaskResult = std::map<std::string, Cell>;

std::string digest(const std::string& text);  // FNV-1a, 16 hex digits

// Every combination of the axes' values, the first axis varying slowest; a UsageError beyond
// kMaxSweepCombinations.
std::vector<std::vector<std::string>> combinations_of(const std::vector<SweepAxis>& axes);

// The (combination, seed index) tasks, combinations in order, seeds within.
std::vector<std::pair<std::size_t, std::size_t>> tasks_of(const std::vector<std::size_t>& seed_count);

// What a shard must agree on with the others to merge: the grid, not the results.
Json grid_json(const Grid& g);
// The grid of a shard file, checked (std::runtime_error naming the key otherwise).
Grid grid_from_json(const Json& j);
// The tasks of shard k/n (file) into done, each checked to belong to that shard of the grid.
void read_shard_tasks(const Json& j, const std::string& file, const Grid& grid, int k, int n,
                      std::map<std::size_t, TaskResult>& done);
// A shard's whole number: an integer (not 1.7, not "1") in [lo, hi], or the error naming its key.
std::uint64_t whole_in(const Json& j, const std::string& key, std::uint64_t lo, std::uint64_t hi);

}  // namespace hallway::harness
