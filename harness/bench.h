// `hallway bench`: performance figures measured in one run, so ratios compare like with like.
#pragma once

#include <string>
#include <vector>

namespace hallway::harness {

// Arguments after "bench". Prints a table on stdout; with --out also JSON. Returns the exit code.
int run_bench(const std::vector<std::string>& args);

}  // namespace hallway::harness
