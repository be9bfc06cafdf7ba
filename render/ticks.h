// "Nice" axis ticks: steps of 1, 2 or 5 times a power of ten, and their labels.
#pragma once

#include <string>
#include <vector>

namespace hallway::render {

// Smallest nice step >= v (v > 0); 1 for non-positive or non-finite v.
double nice_step_at_least(double v);
// Largest nice step <= v (v > 0); 1 for non-positive or non-finite v.
double nice_step_at_most(double v);

// The multiples of step within [lo, hi] (a hair of tolerance at the ends), at most 1000.
std::vector<double> tick_values(double lo, double hi, double step);

// Digits after the point that show every multiple of step exactly.
int decimals_for_step(double step);
// Fixed-point label; never "-0".
std::string format_tick(double value, int decimals);

}  // namespace hallway::render
