// The `hallway bench ...` commands behind the parser of cli.cpp (cli_commands.h runs the others).
#pragma once

#include <string>

#include "harness/app/cli_commands.h"

namespace hallway::harness {

// The one DATASET_DIR of a command that takes one (UsageError naming the command otherwise).
std::string one_dataset(const CommandTexts& a, const std::string& command);

// `bench SUB` ("keyframes", "relocalize", "scaling", "run", "twin"; "" or "csm": bench csm).
int run_bench_command(const std::string& sub, const CommandTexts& a);

}  // namespace hallway::harness
