// Wall time for the benches and the run loop: one steady clock, milliseconds since a start.
#pragma once

#include <chrono>

namespace hallway::harness {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace hallway::harness
