// The reader of a `localizer:` block, a scenario's or a --set document's (localizer_settings.h):
// one small reader per section, each falling back to the value already in the struct.
#include <algorithm>
#include <cstdio>

#include "config/yaml_reader.h"
#include "harness/run/localizer_settings.h"

namespace hallway::harness {
namespace {

using config::YamlMap;

void read_csm(YamlMap& c, localizer::CsmConfig& csm) {
  csm.linear_window_m = c.number("linear_window_m", csm.linear_window_m);
  csm.angular_window_rad = c.degrees("angular_window_deg", csm.angular_window_rad);
  csm.angular_step_rad = c.degrees("angular_step_deg", csm.angular_step_rad);
  csm.min_angular_step_rad = c.degrees("min_angular_step_deg", csm.min_angular_step_rad);
  csm.max_angular_step_rad = std::max(csm.max_angular_step_rad, csm.min_angular_step_rad);
  csm.rotation_group = c.integer("rotation_group", csm.rotation_group);
  // At least 2: one cell is no hierarchy at all, an exhaustive search (issue 12, item 9).
  csm.coarse_cells = c.integer("coarse_cells", csm.coarse_cells);
  csm.score_to_log_likelihood = c.number("score_to_log_likelihood", csm.score_to_log_likelihood);
  csm.prior_weight = c.number("prior_weight", csm.prior_weight);
  csm.prior_cap_sigma = c.number("prior_cap_sigma", csm.prior_cap_sigma);
  csm.refine = c.boolean("refine", csm.refine);
}

void read_gate(YamlMap& c, localizer::GateConfig& g) {
  g.min_score = c.number("min_score", g.min_score);
  g.min_matching_rate = c.number("min_matching_rate", g.min_matching_rate);
  g.max_translation_sigma_m = c.number("max_translation_sigma_m", g.max_translation_sigma_m);
  g.max_mahalanobis = c.number("max_mahalanobis", g.max_mahalanobis);
  g.lost_after_rejections = c.integer("lost_after_rejections", g.lost_after_rejections);
  g.lost_translation_sigma_m = c.number("lost_translation_sigma_m", g.lost_translation_sigma_m);
  g.lost_linear_window_m = c.number("lost_linear_window_m", g.lost_linear_window_m);
  g.lost_angular_window_rad = c.degrees("lost_angular_window_deg", g.lost_angular_window_rad);
  g.found_margin = c.number("found_margin", g.found_margin);
  g.found_after_scans = c.integer("found_after_scans", g.found_after_scans);
  g.found_agreement_m = c.number("found_agreement_m", g.found_agreement_m);
  g.found_agreement_rad = c.degrees("found_agreement_deg", g.found_agreement_rad);
}

void read_odometry_check(YamlMap& c, localizer::OdometryCheckConfig& o) {
  o.enabled = c.boolean("enabled", o.enabled);
  o.max_speed_mps = c.number("max_speed_mps", o.max_speed_mps);
  o.max_turn_rate_rad_s = c.degrees("max_turn_rate_deg_s", o.max_turn_rate_rad_s);
  o.reach_floor_m = c.number("reach_floor_m", o.reach_floor_m);
  o.reach_floor_rad = c.degrees("reach_floor_deg", o.reach_floor_rad);
  o.mahalanobis = c.number("mahalanobis", o.mahalanobis);
  o.screen_mahalanobis = c.number("screen_mahalanobis", o.screen_mahalanobis);
  o.window_scans = c.integer("window_scans", o.window_scans);
  o.suspect_after = c.integer("suspect_after", o.suspect_after);
  o.clear_after = c.integer("clear_after", o.clear_after);
  o.clear_rate_margin = c.number("clear_rate_margin", o.clear_rate_margin);
  o.fit_sigmas = c.number("fit_sigmas", o.fit_sigmas);
  o.fit_norm_gain = c.number("fit_norm_gain", o.fit_norm_gain);
  o.sigma_per_m = c.number("sigma_per_m", o.sigma_per_m);
  o.translation_sigma_m = c.number("translation_sigma_m", o.translation_sigma_m);
  o.rotation_sigma_per_rad = c.number("rotation_sigma_per_rad", o.rotation_sigma_per_rad);
  o.rotation_sigma_rad = c.degrees("rotation_sigma_deg", o.rotation_sigma_rad);
  o.linear_window_m = c.number("linear_window_m", o.linear_window_m);
  o.angular_window_rad = c.degrees("angular_window_deg", o.angular_window_rad);
}

void read_recovery(YamlMap& c, localizer::RecoveryConfig& r, localizer::GlobalSearchConfig& g) {
  r.enabled = c.boolean("enabled", r.enabled);
  r.history_scans = c.integer("history_scans", r.history_scans);
  r.every_scans = c.integer("every_scans", r.every_scans);
  r.check_every_scans = c.integer("check_every_scans", r.check_every_scans);
  r.confirm_lost_fixes = c.boolean("confirm_lost_fixes", r.confirm_lost_fixes);
  g.resolution_m = c.number("search_resolution_m", g.resolution_m);
  g.found_margin = c.number("found_margin", g.found_margin);
  g.min_score = c.number("min_score", g.min_score);
}

void read_segmentation(YamlMap& c, localizer::SegmentationConfig& g) {
  g.max_missing_beams = c.integer("max_missing_beams", g.max_missing_beams);
  g.breakpoint_lambda_rad = c.degrees("breakpoint_lambda_deg", g.breakpoint_lambda_rad);
  g.breakpoint_sigma_m = c.number("breakpoint_sigma_m", g.breakpoint_sigma_m);
  g.split_distance_m = c.number("split_distance_m", g.split_distance_m);
  g.min_points = c.integer("min_points", g.min_points);
  g.min_length_m = c.number("min_length_m", g.min_length_m);
}

void read_linefit(YamlMap& c, localizer::LineFitConfig& f) {
  f.range_sigma_m = c.number("range_sigma_m", f.range_sigma_m);
  f.bearing_sigma_rad = c.degrees("bearing_sigma_deg", f.bearing_sigma_rad);
  f.max_iterations = c.integer("max_iterations", f.max_iterations);
  f.tolerance_rad = c.degrees("tolerance_deg", f.tolerance_rad);
}

void read_environment(YamlMap& c, localizer::EnvironmentConfig& e) {
  e.varsigma = c.number("varsigma", e.varsigma);
  e.d_m = c.number("d_m", e.d_m);
  e.max_range_m = c.number("max_range_m", e.max_range_m);
  const std::string current = e.pairing == localizer::LinePairing::kAllAdjacent ? "adjacent" : "longest";
  const std::string pairing = c.choice("pairing", current);
  e.pairing =
      pairing == "adjacent" ? localizer::LinePairing::kAllAdjacent : localizer::LinePairing::kLongestAndNeighbours;
}

void read_fusion(YamlMap& c, localizer::FusionConfig& f) {
  f.p = c.number("p", f.p);
  auto& o = f.odometry;
  o.translation_sigma_per_sqrt_m = c.number("odometry_translation_sigma_m_per_sqrt_m", o.translation_sigma_per_sqrt_m);
  o.rotation_sigma_per_sqrt_m = c.degrees("odometry_rotation_sigma_deg_per_sqrt_m", o.rotation_sigma_per_sqrt_m);
  o.rotation_sigma_per_sqrt_rad = c.number("odometry_rotation_sigma_rad_per_sqrt_rad", o.rotation_sigma_per_sqrt_rad);
  o.translation_floor_m = c.number("odometry_translation_floor_m", o.translation_floor_m);
  o.rotation_floor_rad = c.degrees("odometry_rotation_floor_deg", o.rotation_floor_rad);
  f.csm_covariance_scale = c.number("csm_covariance_scale", f.csm_covariance_scale);
  f.csm_translation_floor_m = c.number("csm_translation_floor_m", f.csm_translation_floor_m);
  f.csm_rotation_floor_rad = c.degrees("csm_rotation_floor_deg", f.csm_rotation_floor_rad);
  f.initial_translation_sigma_m = c.number("initial_translation_sigma_m", f.initial_translation_sigma_m);
  f.initial_rotation_sigma_rad = c.degrees("initial_rotation_sigma_deg", f.initial_rotation_sigma_rad);
}

void read_ransac(YamlMap& c, localizer::RansacLineConfig& r) {
  r.max_trials = c.integer("max_trials", r.max_trials);
  r.inlier_distance_m = c.number("inlier_distance_m", r.inlier_distance_m);
  r.min_inliers = c.integer("min_inliers", r.min_inliers);
  r.max_point_gap_m = c.number("max_point_gap_m", r.max_point_gap_m);
  r.min_length_m = c.number("min_length_m", r.min_length_m);
  r.max_lines = c.integer("max_lines", r.max_lines);
  r.seed = std::uint32_t(c.integer("seed", int(r.seed)));
}

void read_icp(YamlMap& c, localizer::IcpConfig& i) {
  i.max_iterations = c.integer("max_iterations", i.max_iterations);
  i.max_correspondence_m = c.number("max_correspondence_m", i.max_correspondence_m);
  i.translation_tolerance_m = c.number("translation_tolerance_m", i.translation_tolerance_m);
  i.rotation_tolerance_rad = c.degrees("rotation_tolerance_deg", i.rotation_tolerance_rad);
  i.degenerate_ratio = c.number("degenerate_ratio", i.degenerate_ratio);
  i.normal_radius_m = c.number("normal_radius_m", i.normal_radius_m);
  i.max_flatness = c.number("max_flatness", i.max_flatness);
  i.min_inliers = c.integer("min_inliers", i.min_inliers);
  i.measurement_sigma_m = c.number("measurement_sigma_m", i.measurement_sigma_m);
  i.prior_point_sigma_m = c.number("prior_point_sigma_m", i.prior_point_sigma_m);
  i.measurement_sigma_rad = c.degrees("measurement_sigma_deg", i.measurement_sigma_rad);
}

// An optional sub-map read by read(), which must leave no key unread.
template <typename Read>
void read_section(YamlMap& y, const std::string& key, Read read) {
  if (auto m = y.optional_map(key)) {
    read(*m);
    m->finish();
  }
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
  map_resolution_m = y.number("map_resolution_m", map_resolution_m);
  // At most 0.5 m: a flatter field leaves the branch and bound nothing to prune (issue 12, item 9).
  config.field.sigma_m = y.number("likelihood_sigma_m", config.field.sigma_m);
  read_section(y, "csm", [&](YamlMap& c) { read_csm(c, config.csm); });
  read_section(y, "segmentation", [&](YamlMap& c) { read_segmentation(c, config.segmentation); });
  read_section(y, "linefit", [&](YamlMap& c) { read_linefit(c, config.linefit); });
  read_section(y, "environment", [&](YamlMap& c) { read_environment(c, config.environment); });
  read_section(y, "fusion", [&](YamlMap& c) { read_fusion(c, config.fusion); });
  read_section(y, "ransac", [&](YamlMap& c) { read_ransac(c, config.ransac); });
  read_section(y, "icp", [&](YamlMap& c) { read_icp(c, config.icp); });
  read_section(y, "gate", [&](YamlMap& c) { read_gate(c, config.gate); });
  read_section(y, "odometry_check", [&](YamlMap& c) { read_odometry_check(c, config.odometry_check); });
  read_section(y, "recovery", [&](YamlMap& c) { read_recovery(c, config.recovery, config.global); });
  if (const std::string problem = search_work_problem(map_resolution_m, config); !problem.empty())
    y.fail(problem.find("gate.lost_") != std::string::npos        ? "gate"
           : problem.find("odometry_check.") != std::string::npos ? "odometry_check"
                                                                  : "csm",
           problem);
  y.finish();
}

}  // namespace hallway::harness
