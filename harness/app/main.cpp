#include <string>
#include <vector>

#include "harness/app/cli.h"
#include "harness/formats/staged_dir.h"

int main(int argc, char** argv) {
  hallway::harness::install_interrupt_cleanup();  // SIGINT/SIGTERM remove staging folders (exit 130/143)
  std::vector<std::string> args(argv + 1, argv + argc);
  return hallway::harness::run_cli(args);
}
