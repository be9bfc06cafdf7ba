// The exception types for bad user input: ConfigError for a file (YAML, map images), UsageError
// for a command line. Loaders and option readers are the only code that throws them; the command
// line turns both into exit status 2 (harness/formats/errors.h lists every type it catches).
#pragma once

#include <stdexcept>
#include <string>

namespace hallway::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A bad command line: one message, exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace hallway::config
