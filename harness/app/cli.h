// The `hallway` command line (shared/docs/design.md, "Command line"). Exit status: 0 when
// everything ran and every expect bound held, 1 when a bound failed, 2 on bad input, 3 on an I/O or
// environment failure.
#pragma once

#include <string>
#include <vector>

namespace hallway::harness {

// The exit statuses, one home for cli.cpp and cli_commands.cpp.
inline constexpr int kExitOk = 0, kExitBoundFailed = 1, kExitBadInput = 2, kExitIoFailure = 3;

int run_cli(const std::vector<std::string>& args);

}  // namespace hallway::harness
