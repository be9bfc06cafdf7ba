// The one exception type for bad user input (YAML, map images, command line values). Loaders are
// the only code that throws it; the command line turns it into exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace hallway::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hallway::config
