// `hallway sweep` and `hallway merge`: runs a scenario over every combination of parameter values
// and tabulates the variants' accuracy, so a default (e.g. ς, d and p of Algorithm 3) can be
// justified and rechecked; on one machine, or as disjoint shards on many that `merge` combines.
#pragma once

#include <string>
#include <vector>

namespace hallway::harness {

struct SweepAxis {
  std::string key;  // dotted path into the scenario YAML, e.g. localizer.fusion.p
  std::vector<std::string> values;
};

struct SweepOptions {
  std::string scenario;  // SCENARIO.yaml
  std::vector<SweepAxis> axes;
  int seeds = 0;                      // 0: the scenario's
  std::vector<std::string> variants;  // empty: the scenario's
  int jobs = 1;
  // --shard K/N: run the tasks t (one per combination x seed, combinations in row order, seeds
  // within) with t mod N = K - 1. Round robin over the whole grid, so every shard gets a near-equal
  // share of combinations and seeds.
  int shard = 1, shards = 1;
  bool sharded = false;  // --shard given (also 1/1: a one-task Slurm array still writes a shard)
  std::string out;       // FILE.json: the sweep's JSON, or with --shard the shard's (what merge reads)
  std::string figure;    // FILE.png: RMSE against each swept parameter, one line per variant
};

// "KEY=V1,V2,..." of --set (UsageError on a malformed one).
SweepAxis parse_sweep_axis(const std::string& text);
// "K/N" of --shard, 1 <= K <= N <= 10000 (UsageError otherwise).
void parse_shard(const std::string& text, int& shard, int& shards);

// Prints a markdown table on stdout (a shard: a summary line). Returns the exit code.
int run_sweep(const SweepOptions& options);

// Combines shard files into exactly the JSON, table and figure of the unsharded sweep. A missing,
// duplicated or mismatched shard, or a file that is not a shard, throws UsageError naming it.
int run_merge(const std::vector<std::string>& shard_files, const std::string& out, const std::string& figure);

}  // namespace hallway::harness
