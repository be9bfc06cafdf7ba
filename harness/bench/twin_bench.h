// `hallway bench twin DATASET_DIR`: how well the log's twin (twin/twin_fit.h) predicts the log.
// The log is replayed, and its twin simulated with `seeds` seeds and each simulated log replayed
// through the same pipeline (twin/twin_dataset.h), for every variant, clean and under each replay
// fault. Per cell (variant × condition): the real APE (eq 11 at the held-out keyframes), the
// simulated mean and spread (σ over seeds), their ratio. Over all cells: Kendall's τ-b between the
// real and the simulated values (do the two rank the cells alike?) and the share of cells whose
// simulated mean is within a factor 2 of the real APE.
//
// The conditions are the robustness check's faults, and the odometry lies at fixed fractions of
// the log's duration (nothing names a dataset). A lie's window is set on the real log's clock and
// carried to the twin's, which starts at the first keyframe.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/formats/json.h"
#include "harness/twin/twin_fit.h"

namespace hallway::harness {

struct TwinBenchConfig {
  int seeds = 5;
  std::vector<std::string> variants = {"csm", "csm_linefit", "icp_ransac", "csm_info"};
  std::vector<std::string> conditions;  // empty: every one of twin_conditions()
  int jobs = 1;
  std::filesystem::path figure;  // the real-against-simulated figure (PNG), or empty
};

// The condition names, in table order.
const std::vector<std::string>& twin_conditions();

struct TwinCell {
  std::string variant;
  std::string condition;
  double real_m = 0.0;
  std::vector<double> sim_m;  // per seed
  double sim_mean_m = 0.0;
  double sim_spread_m = 0.0;
  double ratio = 0.0;  // sim_mean / real
};

struct TwinBenchResult {
  std::string dataset;
  TwinFit fit;
  std::vector<TwinCell> cells;
  double kendall_tau = 0.0;
  double within_factor_2 = 0.0;     // share of cells, [0, 1]
  std::vector<double> sim_wall_s;   // per seed, the simulation alone
  std::vector<double> seed_wall_s;  // per seed, simulation and every replay of its log
  double wall_s = 0.0;
};

// Kendall's τ-b of two equally long lists (ties counted as in τ-b; 0 for fewer than 2 pairs).
double kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b);

TwinBenchResult run_twin_bench(const std::string& dataset_folder, const TwinBenchConfig& config);
std::string twin_bench_table(const TwinBenchResult& r);
Json twin_bench_json(const TwinBenchResult& r);

// `hallway figures --twin FILE.json [--out DIR]`: the figure of a bench's JSON, DIR/twin.png.
// Throws config::ConfigError naming the file when it is not a bench twin JSON.
std::string draw_twin_figure_from_json(const std::filesystem::path& json, const std::filesystem::path& dir);

}  // namespace hallway::harness
