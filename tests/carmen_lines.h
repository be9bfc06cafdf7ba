// CARMEN lines written by hand for the log and dataset tests: a FLASER line with known ranges,
// estimate, odometry and stamp, and the number formatting it uses.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "localizer/pose2.h"

namespace hallway::test {

inline std::string join(const std::vector<std::string>& tokens) {
  std::string s;
  for (const std::string& t : tokens) s += (s.empty() ? "" : " ") + t;
  return s;
}

inline std::string fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

// A FLASER line with `n` ranges 0.50, 0.51, ... (the last `no_returns` of them = 50.00), the
// estimate triple `est` and the odometry `odom`.
inline std::string flaser_line(int n, const localizer::Pose2& est, const localizer::Pose2& odom,
                               const std::string& stamp, int no_returns = 0) {
  std::vector<std::string> t{"FLASER", std::to_string(n)};
  for (int i = 0; i < n; ++i) t.push_back(i >= n - no_returns ? "50.00" : fixed(0.5 + 0.01 * i, 2));
  for (const localizer::Pose2& p : {est, odom}) {
    t.push_back(fixed(p.x, 6));
    t.push_back(fixed(p.y, 6));
    t.push_back(fixed(p.theta, 6));
  }
  t.push_back(stamp);
  t.push_back("bag");
  t.push_back("0");
  return join(t);
}

}  // namespace hallway::test
