#include <string>
#include <vector>

#include "harness/cli.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return hallway::harness::run_cli(args);
}
