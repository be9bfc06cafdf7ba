// The `hallway` command line (shared/docs/design.md, "Command line"). Exit status: 0 when
// everything ran and every expect bound held, 1 when a bound failed, 2 on bad input.
#pragma once

#include <string>
#include <vector>

namespace hallway::harness {

int run_cli(const std::vector<std::string>& args);

}  // namespace hallway::harness
