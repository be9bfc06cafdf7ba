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
  return hallway::harness::run_cli(args);
}
