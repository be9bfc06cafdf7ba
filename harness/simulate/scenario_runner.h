// Runs one scenario for its seeds and writes its results folder (design: "Outputs of hallway run").
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "harness/run/external_localizer.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/scenario_report.h"

namespace hallway::harness {

struct RunOptions {
  std::filesystem::path out = "results";
  std::optional<std::uint64_t> seed;  // --seed N: this one seed
  std::optional<int> seeds;           // --seeds N: N seeds from the scenario's seed on
  std::vector<std::string> variants;  // --variants: overrides the scenario's list
  bool figures = true;
  int jobs = 1;  // --jobs: simulations and (seed, variant) tracks at a time; outputs do not depend on it
  std::function<void(const std::string&)> progress;
  // --external NAME=COMMAND: more variants, each a child process per (seed) run, after the others.
  std::vector<ExternalSpec> externals;
  ExternalSettings external;  // --external-protocol, --external-timeout-s, --external-startup-timeout-s
  bool write_bag = false;     // --write-bag: the first seed's readings and tracks as run.bag (run/run_bag.h)
};

// The seeds and variants a scenario runs with under the options.
std::vector<std::uint64_t> seeds_for(const Scenario& scenario, const RunOptions& options);
std::vector<std::string> variants_for(const Scenario& scenario, const RunOptions& options);

// Writes <out>/<name>/ whole (or nothing, when it throws). Returns the result, with `passed`.
ScenarioResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace hallway::harness
