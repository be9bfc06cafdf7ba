// `hallway twin DATASET_DIR --out DIR`: the twin of a log as files a user can run and edit:
// world.yaml + map.pgm (a map_server world), trajectory.tum (the route), twin.yaml (the scenario:
// `hallway run DIR/twin.yaml`), twin.json (every fitted value with its spread, and the counts).
#pragma once

#include <filesystem>
#include <string>

#include "harness/formats/json.h"
#include "harness/twin/twin_fit.h"

namespace hallway::harness {

inline constexpr const char* kTwinScenarioFile = "twin.yaml";

// The scenario text of a twin (world.yaml and trajectory.tum beside it).
std::string twin_scenario_yaml(const TwinFit& fit, int seeds);
Json twin_json(const TwinFit& fit);
// The fitted values, one line each with their spread, for the terminal.
std::string twin_summary(const TwinFit& fit);

// Writes the twin's files into dir (which must exist and be empty or ours).
void write_twin_files(const std::filesystem::path& dir, const TwinFit& fit, int seeds = 5);

// The command: loads the dataset, fits, prints the summary and writes `out` whole (a StagedDir).
int run_twin_command(const std::string& dataset_folder, const std::filesystem::path& out);

}  // namespace hallway::harness
