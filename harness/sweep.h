// `hallway sweep`: runs a scenario over every combination of parameter values and tabulates the
// variants' accuracy, so a default (e.g. ς, d and p of Algorithm 3) can be justified and rechecked.
#pragma once

#include <string>
#include <vector>

namespace hallway::harness {

// Arguments after "sweep". Prints a markdown table on stdout; --out FILE.json also writes JSON.
int run_sweep(const std::vector<std::string>& args);

}  // namespace hallway::harness
