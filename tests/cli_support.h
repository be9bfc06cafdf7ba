// Runs the `hallway` command line in-process for the tests, capturing what it prints.
#pragma once

#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "harness/app/cli.h"

namespace hallway::test {

// Returns the exit code and what the command printed on stderr (stdout is swallowed).
inline std::pair<int, std::string> cli(const std::vector<std::string>& args) {
  std::ostringstream err, out;
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  const int code = harness::run_cli(args);
  std::cerr.rdbuf(old_err);
  std::cout.rdbuf(old_out);
  return {code, err.str()};
}

}  // namespace hallway::test
