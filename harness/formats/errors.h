// Every exception type the command line turns into an exit status (harness/app/cli.cpp), in one
// place: bad input is exit 2 (config::ConfigError for a file, config::UsageError for a command
// line, LogError for a log), an I/O failure is exit 3 (IoError). Anything else is a bug.
#pragma once

#include <stdexcept>

#include "config/config_error.h"

namespace hallway::harness {

// A log or dataset file that cannot be read or parsed: the message names the path and, for a line,
// its 1-based number ("aces.clf:17: FLASER expects 191 tokens for 180 beams, got 190").
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output that cannot be written (a full disk, a folder where a file should go, no permission),
// or no GL for the figures: exit 3, keeping 2 for bad input.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hallway::harness
