// The reader of a `localizer:` block, a scenario's or a --set document's (localizer_settings.h):
// each section's keys read through their bindings (localizer_keys()), each falling back to the
// value already in the block.
#include <algorithm>
#include <cstdio>
#include <string>

#include "config/yaml_reader.h"
#include "harness/run/localizer_settings.h"

namespace hallway::harness {
namespace {

using config::YamlMap;

// The keys of localizer_keys() directly in `section` ("" for the block's own keys).
void read_keys(YamlMap& m, const std::string& section, LocalizerBlock& b) {
  const std::string prefix = "localizer." + (section.empty() ? "" : section + ".");
  for (const LocalizerKey& k : localizer_keys())
    if (k.key.rfind(prefix, 0) == 0 && k.key.find('.', prefix.size()) == std::string::npos) k.read(m, b);
}

}  // namespace

std::string search_work_problem(double map_resolution_m, const localizer::LocalizerConfig& config) {
  const auto check = [&](const char* keys, double linear_m, double angular_rad) -> std::string {
    const double poses = localizer::csm_window_poses(config.csm, linear_m, angular_rad, map_resolution_m);
    if (poses <= localizer::kMaxCsmWindowPoses) return "";
    char what[400];
    std::snprintf(what, sizeof what,
                  "a search of ±%.3g m and ±%.3g deg at map_resolution_m %.3g would score %.3g poses per scan; at most "
                  "%.0e are allowed (%s, map_resolution_m or csm.angular_step_deg)",
                  linear_m, localizer::rad_to_deg(angular_rad), map_resolution_m, poses, localizer::kMaxCsmWindowPoses,
                  keys);
    return what;
  };
  std::string problem =
      check("csm.linear_window_m, csm.angular_window_deg", config.csm.linear_window_m, config.csm.angular_window_rad);
  if (problem.empty())
    problem = check("gate.lost_linear_window_m, gate.lost_angular_window_deg", config.gate.lost_linear_window_m,
                    config.gate.lost_angular_window_rad);
  if (problem.empty())
    problem = check("odometry_check.linear_window_m, odometry_check.angular_window_deg",
                    config.odometry_check.linear_window_m, config.odometry_check.angular_window_rad);
  return problem;
}

void read_localizer(YamlMap y, double& map_resolution_m, localizer::LocalizerConfig& config) {
  y.use_keys(localizer_block());  // a --set document comes without the scenario's table
  LocalizerBlock b{map_resolution_m, config};
  read_keys(y, "", b);
  for (const config::KeySpec& section : localizer_block().keys) {
    if (section.type != config::KeyType::kMap) continue;
    if (auto m = y.optional_map(section.name)) {
      read_keys(*m, section.name, b);
      m->finish();
    }
  }
  // Derived: the automatic heading step's upper clamp is at least its lower one.
  b.config.csm.max_angular_step_rad = std::max(b.config.csm.max_angular_step_rad, b.config.csm.min_angular_step_rad);
  if (const std::string problem = search_work_problem(b.map_resolution_m, b.config); !problem.empty())
    y.fail(problem.find("gate.lost_") != std::string::npos        ? "gate"
           : problem.find("odometry_check.") != std::string::npos ? "odometry_check"
                                                                  : "csm",
           problem);
  y.finish();
  map_resolution_m = b.map_resolution_m;
  config = b.config;
}

}  // namespace hallway::harness
