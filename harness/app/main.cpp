#include <unistd.h>

#include <opencv2/core/utils/logger.hpp>
#include <string>
#include <vector>

#include "harness/app/cli.h"
#include "harness/formats/staged_dir.h"

int main(int argc, char** argv) {
  hallway::harness::install_interrupt_cleanup();  // SIGINT/SIGTERM remove staging folders (exit 130/143)
  // hallway's own message names the file and what is wrong with it; OpenCV's warnings about the
  // same input ("imread_(...): can't read header") would print first and say less.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  std::vector<std::string> args(argv + 1, argv + argc);
  const int code = hallway::harness::run_cli(args);
  // Interrupted: the watcher removes what the run staged, ends the children and exits 128 + signal;
  // a run that failed meanwhile (its staging folder gone) must not exit first with its own status.
  while (hallway::harness::interrupted()) ::pause();
  hallway::harness::end_children();  // an external's descendants that left its group (setsid)
  return code;
}
