#include "harness/simulate/sweep_figure.h"

#include "harness/figures/figures.h"
#include "harness/formats/csv.h"

namespace hallway::harness {

// Per swept parameter, RMSE (translation, then rotation) against its values, one line per variant;
// with several axes each point is the mean over the other axes' values. Values that are not all
// numbers are placed at 0, 1, 2, ... in the order given, named in the axis title.
void draw_sweep_figure(const std::string& scenario_name, const std::vector<SweepAxis>& axes,
                       const std::vector<std::string>& variants,
                       const std::vector<std::vector<std::string>>& combinations,
                       const std::vector<std::map<std::string, VariantMetrics>>& means, const std::string& png) {
  std::vector<LinePlot> plots;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const SweepAxis& axis = axes[a];
    std::vector<double> x;
    bool numbers = true;
    for (const auto& v : axis.values) numbers = numbers && whole_number(v).has_value();
    std::string order;
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      x.push_back(numbers ? *whole_number(axis.values[i]) : double(i));
      order += (i ? ", " : "") + std::to_string(i) + " = " + axis.values[i];
    }
    const std::string x_label = axis.key + (numbers ? "" : " (" + order + ")");
    const std::string over = axes.size() > 1 ? ", mean over the other parameters" : "";
    LinePlot trans{
        scenario_name + ": translation RMSE against " + axis.key + over, x_label, "translation RMSE [m]", {}};
    LinePlot rot{scenario_name + ": rotation RMSE against " + axis.key + over, x_label, "rotation RMSE [deg]", {}};
    for (const auto& v : variants) {
      std::vector<double> t(axis.values.size(), 0.0), r(axis.values.size(), 0.0), n(axis.values.size(), 0.0);
      for (std::size_t c = 0; c < combinations.size(); ++c) {
        std::size_t i = 0;
        while (combinations[c][a] != axis.values[i]) ++i;
        t[i] += means[c].at(v).rmse_translation_m;
        r[i] += means[c].at(v).rmse_rotation_deg;
        n[i] += 1.0;
      }
      for (std::size_t i = 0; i < n.size(); ++i) t[i] /= n[i], r[i] /= n[i];
      trans.series.push_back({v, x, t});
      rot.series.push_back({v, x, r});
    }
    plots.push_back(trans);
    plots.push_back(rot);
  }
  write_line_plots_png(plots, png);
}

}  // namespace hallway::harness
