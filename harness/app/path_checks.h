// The paths a command reads and writes, checked before it runs: an output never names one of its
// inputs or another output, and nothing it reads or writes lies inside a results folder it is about to replace.
#pragma once

#include <string>
#include <vector>

#include "harness/app/cli_commands.h"

namespace hallway::harness {

// The scenario files of `hallway run`: each file given, and the *.yaml of each folder given (sorted).
std::vector<std::string> scenario_files(const std::vector<std::string>& paths);

// Throws config::UsageError naming the option and both paths on a clash; cmd is "run", "replay",
// "sweep", "merge", "figures" or "bench csm", "bench keyframes", ... Paths are compared resolved
// (absolute, `..` and links followed).
void check_output_paths(const std::string& cmd, const CommandTexts& a);

}  // namespace hallway::harness
