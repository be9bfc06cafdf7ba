#include "render/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hallway::render {

namespace {

constexpr double kMantissas[] = {1.0, 2.0, 5.0, 10.0};

}  // namespace

double nice_step_at_least(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : kMantissas) {
    if (m * p >= v * (1.0 - 1e-9)) return m * p;
  }
  return 10.0 * p;
}

double nice_step_at_most(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  double best = p;
  for (double m : kMantissas) {
    if (m * p <= v * (1.0 + 1e-9)) best = m * p;
  }
  return best;
}

std::vector<double> tick_values(double lo, double hi, double step) {
  std::vector<double> ticks;
  if (!(step > 0.0) || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return ticks;
  const double eps = 1e-6 * step;
  const double first = std::ceil((lo - eps) / step);
  for (int i = 0; i < 1000; ++i) {
    const double v = (first + i) * step;
    if (v > hi + eps) break;
    ticks.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  return ticks;
}

int decimals_for_step(double step) {
  if (!(step > 0.0) || !std::isfinite(step)) return 0;
  return std::clamp(int(std::ceil(-std::log10(step) - 1e-9)), 0, 9);
}

std::string format_tick(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s(buf);
  // "-0.00" after rounding: strip the sign.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace hallway::render
