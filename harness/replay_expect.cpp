#include "harness/replay_expect.h"

#include <limits>

#include "localizer/variants.h"
#include "sim/yaml_reader.h"

namespace hallway::harness {
namespace {

using sim::YamlMap;

void read_variant_bounds(YamlMap y, const std::string& variant, ReplayExpectations& e) {
  const double big = std::numeric_limits<double>::max();
  for (const std::string& metric : replay_metric_names()) {
    for (const bool at_most : {true, false}) {
      const std::string key = (at_most ? "max_" : "min_") + metric;
      if (!y.has(key)) {
        y.number(key, 0.0, 0.0, big);  // marks the key as allowed
        continue;
      }
      e.bounds.push_back({variant, metric, at_most, y.required_number(key, -big, big)});
    }
  }
  y.finish();
}

}  // namespace

ReplayExpectations load_replay_expect(const std::string& path) {
  YamlMap y(sim::load_yaml_file(path), path);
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
