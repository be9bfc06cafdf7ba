#include "harness/eval/replay_expect.h"

#include <limits>
#include <utility>

#include "config/yaml_reader.h"
#include "localizer/variants.h"

namespace hallway::harness {
namespace {

using config::YamlMap;

// The unit of a figure, from its name's suffix (replay_metrics.h names them so).
std::string unit_of(const std::string& metric) {
  for (const auto& [suffix, unit] : {std::pair{"_m", "m"}, {"_deg", "deg"}, {"_m2", "m²"}, {"_deg2", "deg²"}})
    if (metric.size() > std::string(suffix).size() &&
        metric.compare(metric.size() - std::string(suffix).size(), std::string::npos, suffix) == 0)
      return unit;
  return "";
}

const config::KeyBlock& replay_variant_bound_keys() {
  static const config::KeyBlock b = [] {
    config::KeyBlock k{
        "<variant>", "Bounds on one variant's figures in the replay's metrics.json; absent: not bounded", {}};
    for (const std::string& metric : replay_metric_names())
      for (const bool at_most : {true, false})
        k.keys.push_back(config::KeySpec::number((at_most ? "max_" : "min_") + metric, unit_of(metric), 0.0)
                             .no_default()
                             .also("any finite number")
                             .about(std::string(at_most ? "at most" : "at least") + " this " + metric)
                             .eg("1"));
    return k;
  }();
  return b;
}

void read_variant_bounds(YamlMap y, const std::string& variant, ReplayExpectations& e) {
  const double big = std::numeric_limits<double>::max();
  for (const std::string& metric : replay_metric_names()) {
    for (const bool at_most : {true, false}) {
      const std::string key = (at_most ? "max_" : "min_") + metric;
      if (y.present(key)) e.bounds.push_back({variant, metric, at_most, y.required_number(key, -big, big)});
    }
  }
  y.finish();
}

}  // namespace

const config::KeyBlock& replay_expect_keys() {
  static const config::KeyBlock b = [] {
    config::KeyBlock k{"replay expect",
                       "The bounds file of hallway replay --expect FILE.yaml",
                       {config::KeySpec::text("dataset", "")
                            .about("the replayed folder (with --map, the bag file without .bag) must have this name")
                            .eg("aces"),
                        config::KeySpec::text("margin", "").about("how the bounds were set").eg("measured x 1.25")}};
    for (const std::string& name : localizer::variant_names())
      k.keys.push_back(config::KeySpec::map(name, replay_variant_bound_keys())
                           .about("bounds of " + name)
                           .eg("{max_ape_rmse_translation_m: 0.07}"));
    return k;
  }();
  return b;
}

ReplayExpectations load_replay_expect(const std::string& path) {
  YamlMap y(config::load_yaml_file(path), path, "", &replay_expect_keys());
  ReplayExpectations e;
  e.file = path;
  e.dataset = y.string("dataset", "");
  e.margin_note = y.string("margin", "");
  for (const std::string& name : localizer::variant_names())
    if (auto m = y.optional_map(name)) read_variant_bounds(*m, name, e);
  y.finish();
  return e;
}

}  // namespace hallway::harness
