// The figure of a sweep (--figure): per swept parameter, translation and rotation RMSE against its
// values, one line per variant, stacked in one PNG (harness/figures/figures.h draws it).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/eval/metrics.h"
#include "harness/simulate/sweep.h"

namespace hallway::harness {

// means[c]: the variants' means over seeds for combinations[c] (values in the order of axes).
// Throws IoError when the PNG cannot be drawn or written.
void draw_sweep_figure(const std::string& scenario_name, const std::vector<SweepAxis>& axes,
                       const std::vector<std::string>& variants,
                       const std::vector<std::vector<std::string>>& combinations,
                       const std::vector<std::map<std::string, VariantMetrics>>& means, const std::string& png);

}  // namespace hallway::harness
