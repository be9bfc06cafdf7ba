// The files of a run record (run_record.h) in the results folder: per_scan.csv, the table figures
// are redrawn from (its columns: formats/trajectory_io.h kPerScanVariantColumns), and timing.csv.
#pragma once

#include <string>

#include "harness/run/run_record.h"

namespace hallway::harness {

// One row per scan: index (the source's scan index, run.first_scan + row), stamp, and per variant
// x, y, theta, matching rate, long_straight, ℑ (env_measure) and D (env_distance, m), state.
std::string per_scan_csv(const RunRecord& run);
// Wall time of every update (timing.csv), kept apart so that per_scan.csv is deterministic.
std::string timing_csv(const RunRecord& run);

}  // namespace hallway::harness
