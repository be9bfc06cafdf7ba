// A twin's simulated run as a dataset folder that the replay reads like the real one: the scans as
// a CARMEN log (ROBOTLASER1, robot pose = the simulated odometry), and the real log's keyframes and
// relations carried over by time, each to the simulated scan nearest the real stamp (t − t₀), its
// pose the simulated ground truth. The replay then builds the twin's map from its own even
// keyframes, exactly as it does for the log.
#pragma once

#include <cstdint>
#include <filesystem>

#include "harness/formats/dataset.h"
#include "harness/simulate/scenario.h"

namespace hallway::harness {

struct TwinDatasetInfo {
  std::size_t scans = 0;
  std::size_t keyframes = 0;
  std::size_t relations = 0;
  double sim_wall_s = 0.0;  // the simulation's own time
  bool route_finished = false;
};

// Simulates `twin` with `seed` and writes folder/<real.name>.{clf,keyframes.txt,relations}.
TwinDatasetInfo write_twin_dataset(const Scenario& twin, const Dataset& real, double t0_stamp_s, std::uint64_t seed,
                                   const std::filesystem::path& folder);

}  // namespace hallway::harness
