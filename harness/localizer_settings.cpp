#include "harness/localizer_settings.h"

#include <cstdio>
#include <sstream>

#include "harness/scenario.h"
#include "localizer/pose2.h"
#include "sim/config_error.h"
#include "sim/yaml_reader.h"

namespace hallway::harness {
namespace {

using localizer::rad_to_deg;
using B = LocalizerBlock;

constexpr const char* kPrefix = "localizer.";
constexpr const char* kSetFile = "--set";  // the YamlMap "file" of a --set document (stripped from messages)

}  // namespace

// THE KEY TABLE. One row per key of the `localizer:` block that read_localizer (scenario.cpp)
// accepts: the dotted name, a getter in YAML units (rad_to_deg for *_deg keys) and an example value
// (legal, unlike the default). A new config field that the reader learns needs a row here too: the
// test "every key the --set reader accepts has a row in the key table" fails until it has one.
const std::vector<LocalizerKey>& localizer_keys() {
  static const std::vector<LocalizerKey> keys{
      {"localizer.map_resolution_m", [](const B& b) -> SettingValue { return b.map_resolution_m; }, "0.1"},
      {"localizer.likelihood_sigma_m", [](const B& b) -> SettingValue { return b.config.field.sigma_m; }, "0.15"},
      // csm (CsmConfig)
      {"localizer.csm.linear_window_m", [](const B& b) -> SettingValue { return b.config.csm.linear_window_m; }, "0.4"},
      {"localizer.csm.angular_window_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.csm.angular_window_rad); }, "10"},
      {"localizer.csm.angular_step_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.csm.angular_step_rad); }, "0.5"},
      {"localizer.csm.min_angular_step_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.csm.min_angular_step_rad); }, "0.25"},
      {"localizer.csm.coarse_cells", [](const B& b) -> SettingValue { return double(b.config.csm.coarse_cells); },
       "16"},
      {"localizer.csm.rotation_group", [](const B& b) -> SettingValue { return double(b.config.csm.rotation_group); },
       "4"},
      {"localizer.csm.score_to_log_likelihood",
       [](const B& b) -> SettingValue { return b.config.csm.score_to_log_likelihood; }, "25"},
      {"localizer.csm.prior_weight", [](const B& b) -> SettingValue { return b.config.csm.prior_weight; }, "0"},
      {"localizer.csm.refine", [](const B& b) -> SettingValue { return b.config.csm.refine; }, "false"},
      // gate (GateConfig, tracking.h)
      {"localizer.gate.min_score", [](const B& b) -> SettingValue { return b.config.gate.min_score; }, "0.4"},
      {"localizer.gate.min_matching_rate", [](const B& b) -> SettingValue { return b.config.gate.min_matching_rate; },
       "0.5"},
      {"localizer.gate.max_translation_sigma_m",
       [](const B& b) -> SettingValue { return b.config.gate.max_translation_sigma_m; }, "1"},
      {"localizer.gate.max_mahalanobis", [](const B& b) -> SettingValue { return b.config.gate.max_mahalanobis; }, "3"},
      {"localizer.gate.lost_after_rejections",
       [](const B& b) -> SettingValue { return double(b.config.gate.lost_after_rejections); }, "5"},
      {"localizer.gate.lost_translation_sigma_m",
       [](const B& b) -> SettingValue { return b.config.gate.lost_translation_sigma_m; }, "1"},
      {"localizer.gate.lost_linear_window_m",
       [](const B& b) -> SettingValue { return b.config.gate.lost_linear_window_m; }, "1"},
      {"localizer.gate.lost_angular_window_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.gate.lost_angular_window_rad); }, "30"},
      {"localizer.gate.found_margin", [](const B& b) -> SettingValue { return b.config.gate.found_margin; }, "0.2"},
      {"localizer.gate.found_after_scans",
       [](const B& b) -> SettingValue { return double(b.config.gate.found_after_scans); }, "5"},
      {"localizer.gate.found_agreement_m", [](const B& b) -> SettingValue { return b.config.gate.found_agreement_m; },
       "0.2"},
      {"localizer.gate.found_agreement_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.gate.found_agreement_rad); }, "5"},
      // recovery (RecoveryConfig, tracking.h) and its whole-map search (GlobalSearchConfig)
      {"localizer.recovery.enabled", [](const B& b) -> SettingValue { return b.config.recovery.enabled; }, "false"},
      {"localizer.recovery.history_scans",
       [](const B& b) -> SettingValue { return double(b.config.recovery.history_scans); }, "20"},
      {"localizer.recovery.every_scans",
       [](const B& b) -> SettingValue { return double(b.config.recovery.every_scans); }, "10"},
      {"localizer.recovery.check_every_scans",
       [](const B& b) -> SettingValue { return double(b.config.recovery.check_every_scans); }, "25"},
      {"localizer.recovery.search_resolution_m",
       [](const B& b) -> SettingValue { return b.config.global.resolution_m; }, "0.2"},
      {"localizer.recovery.found_margin", [](const B& b) -> SettingValue { return b.config.global.found_margin; },
       "0.03"},
      {"localizer.recovery.min_score", [](const B& b) -> SettingValue { return b.config.global.min_score; }, "0.5"},
      // segmentation (SegmentationConfig)
      {"localizer.segmentation.max_missing_beams",
       [](const B& b) -> SettingValue { return double(b.config.segmentation.max_missing_beams); }, "2"},
      {"localizer.segmentation.breakpoint_lambda_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.segmentation.breakpoint_lambda_rad); }, "10"},
      {"localizer.segmentation.breakpoint_sigma_m",
       [](const B& b) -> SettingValue { return b.config.segmentation.breakpoint_sigma_m; }, "0.02"},
      {"localizer.segmentation.split_distance_m",
       [](const B& b) -> SettingValue { return b.config.segmentation.split_distance_m; }, "0.05"},
      {"localizer.segmentation.min_points",
       [](const B& b) -> SettingValue { return double(b.config.segmentation.min_points); }, "7"},
      {"localizer.segmentation.min_length_m",
       [](const B& b) -> SettingValue { return b.config.segmentation.min_length_m; }, "0.2"},
      // linefit (LineFitConfig)
      {"localizer.linefit.range_sigma_m", [](const B& b) -> SettingValue { return b.config.linefit.range_sigma_m; },
       "0.02"},
      {"localizer.linefit.bearing_sigma_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.linefit.bearing_sigma_rad); }, "0.05"},
      {"localizer.linefit.max_iterations",
       [](const B& b) -> SettingValue { return double(b.config.linefit.max_iterations); }, "20"},
      {"localizer.linefit.tolerance_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.linefit.tolerance_rad); }, "0.001"},
      // environment (EnvironmentConfig)
      {"localizer.environment.varsigma", [](const B& b) -> SettingValue { return b.config.environment.varsigma; },
       "0.6"},
      {"localizer.environment.d_m", [](const B& b) -> SettingValue { return b.config.environment.d_m; }, "0.5"},
      {"localizer.environment.max_range_m", [](const B& b) -> SettingValue { return b.config.environment.max_range_m; },
       "8"},
      {"localizer.environment.pairing",
       [](const B& b) -> SettingValue {
         return std::string(b.config.environment.pairing == localizer::LinePairing::kAllAdjacent ? "adjacent"
                                                                                                 : "longest");
       },
       "longest"},
      // fusion (FusionConfig, its OdometryNoiseModel)
      {"localizer.fusion.p", [](const B& b) -> SettingValue { return b.config.fusion.p; }, "0.5"},
      {"localizer.fusion.odometry_translation_sigma_m_per_sqrt_m",
       [](const B& b) -> SettingValue { return b.config.fusion.odometry.translation_sigma_per_sqrt_m; }, "0.2"},
      {"localizer.fusion.odometry_rotation_sigma_deg_per_sqrt_m",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.fusion.odometry.rotation_sigma_per_sqrt_m); }, "3"},
      {"localizer.fusion.odometry_rotation_sigma_rad_per_sqrt_rad",
       [](const B& b) -> SettingValue { return b.config.fusion.odometry.rotation_sigma_per_sqrt_rad; }, "0.3"},
      {"localizer.fusion.odometry_translation_floor_m",
       [](const B& b) -> SettingValue { return b.config.fusion.odometry.translation_floor_m; }, "0.02"},
      {"localizer.fusion.odometry_rotation_floor_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.fusion.odometry.rotation_floor_rad); }, "0.7"},
      {"localizer.fusion.csm_covariance_scale",
       [](const B& b) -> SettingValue { return b.config.fusion.csm_covariance_scale; }, "2"},
      {"localizer.fusion.csm_translation_floor_m",
       [](const B& b) -> SettingValue { return b.config.fusion.csm_translation_floor_m; }, "0.01"},
      {"localizer.fusion.csm_rotation_floor_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.fusion.csm_rotation_floor_rad); }, "0.2"},
      {"localizer.fusion.initial_translation_sigma_m",
       [](const B& b) -> SettingValue { return b.config.fusion.initial_translation_sigma_m; }, "0.05"},
      {"localizer.fusion.initial_rotation_sigma_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.fusion.initial_rotation_sigma_rad); }, "1"},
      // ransac (RansacLineConfig)
      {"localizer.ransac.max_trials", [](const B& b) -> SettingValue { return double(b.config.ransac.max_trials); },
       "200"},
      {"localizer.ransac.inlier_distance_m",
       [](const B& b) -> SettingValue { return b.config.ransac.inlier_distance_m; }, "0.05"},
      {"localizer.ransac.min_inliers", [](const B& b) -> SettingValue { return double(b.config.ransac.min_inliers); },
       "8"},
      {"localizer.ransac.max_point_gap_m", [](const B& b) -> SettingValue { return b.config.ransac.max_point_gap_m; },
       "0.5"},
      {"localizer.ransac.min_length_m", [](const B& b) -> SettingValue { return b.config.ransac.min_length_m; }, "0.2"},
      {"localizer.ransac.max_lines", [](const B& b) -> SettingValue { return double(b.config.ransac.max_lines); },
       "20"},
      {"localizer.ransac.seed", [](const B& b) -> SettingValue { return double(b.config.ransac.seed); }, "7"},
      // icp (IcpConfig)
      {"localizer.icp.max_iterations", [](const B& b) -> SettingValue { return double(b.config.icp.max_iterations); },
       "50"},
      {"localizer.icp.max_correspondence_m",
       [](const B& b) -> SettingValue { return b.config.icp.max_correspondence_m; }, "0.5"},
      {"localizer.icp.translation_tolerance_m",
       [](const B& b) -> SettingValue { return b.config.icp.translation_tolerance_m; }, "0.001"},
      {"localizer.icp.rotation_tolerance_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.icp.rotation_tolerance_rad); }, "0.01"},
      {"localizer.icp.degenerate_ratio", [](const B& b) -> SettingValue { return b.config.icp.degenerate_ratio; },
       "0.01"},
      {"localizer.icp.normal_radius_m", [](const B& b) -> SettingValue { return b.config.icp.normal_radius_m; }, "0.2"},
      {"localizer.icp.max_flatness", [](const B& b) -> SettingValue { return b.config.icp.max_flatness; }, "0.2"},
      {"localizer.icp.min_inliers", [](const B& b) -> SettingValue { return double(b.config.icp.min_inliers); }, "20"},
      {"localizer.icp.measurement_sigma_m", [](const B& b) -> SettingValue { return b.config.icp.measurement_sigma_m; },
       "0.05"},
      {"localizer.icp.prior_point_sigma_m", [](const B& b) -> SettingValue { return b.config.icp.prior_point_sigma_m; },
       "0.1"},
      {"localizer.icp.measurement_sigma_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.icp.measurement_sigma_rad); }, "1"},
  };
  return keys;
}

namespace {

// {parts[i]: {parts[i+1]: ... value}}: the nested maps of a dotted path.
YAML::Node nest(const std::vector<std::string>& parts, std::size_t i, const YAML::Node& value) {
  if (i == parts.size()) return value;
  YAML::Node m(YAML::NodeType::Map);
  m[parts[i]] = nest(parts, i + 1, value);
  return m;
}

std::vector<std::string> split_dots(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream s(path);
  for (std::string p; std::getline(s, p, '.');) parts.push_back(p);
  if (!path.empty() && path.back() == '.') parts.emplace_back();
  return parts;
}

// The reader's message without the "--set:<line>: " of the synthetic document.
std::string reader_message(const std::string& what) {
  const std::string head = std::string(kSetFile) + ":";
  if (what.rfind(head, 0) != 0) return what;
  const std::size_t colon = what.find(": ", head.size());
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

void apply_one(const std::string& set, LocalizerBlock& b) {
  const std::string option = "option --set " + set + ": ";
  const std::size_t eq = set.find('=');
  if (eq == std::string::npos)
    throw sim::ConfigError(option + "expected KEY=VALUE, e.g. localizer.csm.linear_window_m=0.4");
  const std::string key = set.substr(0, eq), text = set.substr(eq + 1);
  if (key.rfind(kPrefix, 0) != 0)
    throw sim::ConfigError(option + "key '" + key +
                           "': keys are the dotted names of a scenario's localizer: block and start with "
                           "'localizer.' (e.g. localizer.csm.linear_window_m)");
  const std::vector<std::string> parts = split_dots(key.substr(std::string(kPrefix).size()));
  for (const auto& p : parts)
    if (p.empty()) throw sim::ConfigError(option + "key '" + key + "': empty name between dots");
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw sim::ConfigError(option + "key '" + key + "': the value is not YAML: " + e.msg);
  }
  try {
    read_localizer(sim::YamlMap(nest(parts, 0, value), kSetFile, "localizer"), b.map_resolution_m, b.config);
  } catch (const sim::ConfigError& e) {
    throw sim::ConfigError(option + reader_message(e.what()));
  }
}

}  // namespace

LocalizerBlock apply_localizer_settings(const std::vector<std::string>& sets, LocalizerBlock base) {
  for (const std::string& set : sets) apply_one(set, base);
  return base;
}

std::string setting_text(const SettingValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", std::get<double>(v));
  return buf;
}

Json localizer_config_json(const LocalizerBlock& b) {
  Json j = Json::object();
  for (const LocalizerKey& k : localizer_keys()) {
    const SettingValue v = k.get(b);
    if (const bool* x = std::get_if<bool>(&v)) j[k.key] = *x;
    if (const double* x = std::get_if<double>(&v)) j[k.key] = *x;
    if (const std::string* x = std::get_if<std::string>(&v)) j[k.key] = *x;
  }
  return j;
}

}  // namespace hallway::harness
