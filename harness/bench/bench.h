// `hallway bench`: performance figures measured in one run, so ratios compare like with like.
#pragma once

#include <string>

namespace hallway::harness {

struct CsmBenchOptions {
  std::string scenario = "scenarios/corridor70.yaml";
  int scans = 400;                // timed scans (--scans)
  int oracle_scans = 60;          // of which matched by the exhaustive oracle too (--oracle-scans)
  int repeat = 3;                 // timed loops; the median is reported
  std::string out;                // JSON file, or empty
  double linear_window_m = -1.0;  // < 0: the scenario's
  double angular_window_deg = -1.0;
};

// `hallway bench [csm]`. Prints a table on stdout; with out also JSON. Returns the exit code.
int run_bench(const CsmBenchOptions& bench);

}  // namespace hallway::harness
