// The bounds file of `hallway replay --expect FILE.yaml`: what CI asserts on a replay, kept beside
// the tests (tests/expect/replay_<dataset>.yaml), not in the dataset folder and not in a scenario.
//
//   dataset: aces                 # optional: the replayed folder must have this name
//   margin: "how the bounds were set (measured value, margin)"
//   csm:                          # a variant name; then max_<figure> or min_<figure>
//     max_ape_rmse_translation_m: 0.12
//     min_relations_count: 1277
//
// <figure> is one of replay_metric_names(). A bound on a variant that does not run is skipped.
#pragma once

#include <string>

#include "config/yaml_keys.h"
#include "harness/eval/bounds.h"

namespace hallway::harness {

// Throws config::ConfigError naming file, line and key on any bad input (unknown key, variant or
// figure, a value that is not a number).
ReplayExpectations load_replay_expect(const std::string& path);

// The key table (config/yaml_keys.h) of the file: the loader reads through it, and hallway_docs
// prints it into docs/yaml-reference.md and docs/hallway-replay-expect.schema.json.
const config::KeyBlock& replay_expect_keys();

}  // namespace hallway::harness
