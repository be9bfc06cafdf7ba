// The key table of the `localizer:` block (localizer_settings.h): one row per key, with its
// getter (the value in YAML units, so metrics.json can record it), an example, and its type, unit,
// range and doc for the reader and the reference.
#include "harness/run/localizer_key_rows.h"
#include "harness/run/localizer_settings.h"
#include "localizer/pose2.h"

namespace hallway::harness {
namespace {

using localizer::rad_to_deg;
using B = LocalizerBlock;
using K = config::KeySpec;

using key_rows::flag;
using key_rows::num;
using key_rows::pick;
using key_rows::pos;
using key_rows::whole;

std::vector<LocalizerKey> top_rows() {
  return {
      {"localizer.map_resolution_m", [](const B& b) -> SettingValue { return b.map_resolution_m; }, "0.1",
       num("m", 0.005, 1.0, "cell size of the localizer's map (a replay's --resolution)")},
      {"localizer.likelihood_sigma_m", [](const B& b) -> SettingValue { return b.config.field.sigma_m; }, "0.15",
       pos("m", 0.0, 0.5,
           "σ of the likelihood field's Gaussian smear; at most 0.5 m, since a flatter field leaves the branch and "
           "bound nothing to prune")},
  };
}

// csm (CsmConfig)
std::vector<LocalizerKey> csm_rows() {
  return {
      {"localizer.csm.linear_window_m", [](const B& b) -> SettingValue { return b.config.csm.linear_window_m; }, "0.4",
       num("m", 0.0, 5.0, "± search window in x and in y around the prediction")},
      {"localizer.csm.angular_window_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.csm.angular_window_rad); }, "10",
       num("deg", 0.0, 180.0, "± search window around the predicted heading")},
      {"localizer.csm.angular_step_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.csm.angular_step_rad); }, "0.5",
       num("deg", 0.0, 10.0,
           "heading step of the search; 0: automatic (resolution / farthest endpoint range, clamped)")},
      {"localizer.csm.min_angular_step_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.csm.min_angular_step_rad); }, "0.25",
       num("deg", 0.01, 10.0, "the smallest automatic heading step (and the work bound's step)")},
      {"localizer.csm.coarse_cells", [](const B& b) -> SettingValue { return double(b.config.csm.coarse_cells); }, "16",
       whole(2, 64,
             "block edge of the lowest-resolution table, cells (rounded up to 2^n); at least 2, since one cell is an "
             "exhaustive search")},
      {"localizer.csm.rotation_group", [](const B& b) -> SettingValue { return double(b.config.csm.rotation_group); },
       "4", whole(1, 64, "headings sharing one top-level bound")},
      {"localizer.csm.score_to_log_likelihood",
       [](const B& b) -> SettingValue { return b.config.csm.score_to_log_likelihood; }, "25",
       pos("", 0.0, 1e4, "covariance: log p = this · (mean score − best)")},
      {"localizer.csm.prior_weight", [](const B& b) -> SettingValue { return b.config.csm.prior_weight; }, "0",
       num("", 0.0, 1e4, "weight of the motion prior (eq 2) in the match score; 0: none")},
      {"localizer.csm.prior_cap_sigma", [](const B& b) -> SettingValue { return b.config.csm.prior_cap_sigma; }, "3",
       num("", 0.0, 100.0,
           "the robust prior: eq 2's penalty capped at that of a pose this many σ from the prediction; 0: uncapped")},
      {"localizer.csm.refine", [](const B& b) -> SettingValue { return b.config.csm.refine; }, "false",
       flag("sub-cell refinement of the lattice winner")},
  };
}

// gate (GateConfig, tracking.h)
std::vector<LocalizerKey> gate_rows() {
  return {
      {"localizer.gate.min_score", [](const B& b) -> SettingValue { return b.config.gate.min_score; }, "0.4",
       num("", 0.0, 1.0, "a match below this mean endpoint likelihood is rejected")},
      {"localizer.gate.min_matching_rate", [](const B& b) -> SettingValue { return b.config.gate.min_matching_rate; },
       "0.5", num("", 0.0, 1.0, "a match with fewer endpoints within one cell of an occupied cell is rejected")},
      {"localizer.gate.max_translation_sigma_m",
       [](const B& b) -> SettingValue { return b.config.gate.max_translation_sigma_m; }, "1",
       pos("m", 0.0, 100.0, "a match with a larger translation σ is rejected")},
      {"localizer.gate.max_mahalanobis", [](const B& b) -> SettingValue { return b.config.gate.max_mahalanobis; }, "3",
       pos("", 0.0, 1e6, "a jump farther than this against P⁻ + R (√χ², 3 dof) is rejected")},
      {"localizer.gate.lost_after_rejections",
       [](const B& b) -> SettingValue { return double(b.config.gate.lost_after_rejections); }, "5",
       whole(1, 1000000, "consecutive rejected scans after which the variant is lost")},
      {"localizer.gate.lost_translation_sigma_m",
       [](const B& b) -> SettingValue { return b.config.gate.lost_translation_sigma_m; }, "1",
       pos("m", 0.0, 100.0, "predicted translation σ beyond which the variant is lost")},
      {"localizer.gate.lost_linear_window_m",
       [](const B& b) -> SettingValue { return b.config.gate.lost_linear_window_m; }, "1",
       pos("m", 0.0, 10.0, "± search window in x and y while lost")},
      {"localizer.gate.lost_angular_window_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.gate.lost_angular_window_rad); }, "30",
       pos("deg", 0.0, 180.0, "± heading window while lost")},
      {"localizer.gate.found_margin", [](const B& b) -> SettingValue { return b.config.gate.found_margin; }, "0.2",
       num("", 0.0, 1.0, "found: score and matching rate this much above the minimums")},
      {"localizer.gate.found_after_scans",
       [](const B& b) -> SettingValue { return double(b.config.gate.found_after_scans); }, "5",
       whole(1, 1000, "consecutive agreeing candidates that make a fix")},
      {"localizer.gate.found_agreement_m", [](const B& b) -> SettingValue { return b.config.gate.found_agreement_m; },
       "0.2", pos("m", 0.0, 10.0, "candidates agree through the odometry within this translation")},
      {"localizer.gate.found_agreement_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.gate.found_agreement_rad); }, "5",
       pos("deg", 0.0, 180.0, "... and within this rotation")},
  };
}

// recovery (RecoveryConfig, tracking.h) and its whole-map search (GlobalSearchConfig)
std::vector<LocalizerKey> recovery_rows() {
  return {
      {"localizer.recovery.enabled", [](const B& b) -> SettingValue { return b.config.recovery.enabled; }, "false",
       flag("a lost variant asks the whole-map search (when it has one)")},
      {"localizer.recovery.history_scans",
       [](const B& b) -> SettingValue { return double(b.config.recovery.history_scans); }, "20",
       whole(0, 1000, "scans before the current one joined into the query")},
      {"localizer.recovery.every_scans",
       [](const B& b) -> SettingValue { return double(b.config.recovery.every_scans); }, "10",
       whole(1, 100000, "while lost, one search every this many scans")},
      {"localizer.recovery.check_every_scans",
       [](const B& b) -> SettingValue { return double(b.config.recovery.check_every_scans); }, "25",
       whole(0, 1000000, "while tracking, a whole-map check every this many scans; 0: never")},
      {"localizer.recovery.confirm_lost_fixes",
       [](const B& b) -> SettingValue { return b.config.recovery.confirm_lost_fixes; }, "true",
       flag("while lost after tracking, a fix counts only when the next search confirms it through the odometry")},
      {"localizer.recovery.search_resolution_m",
       [](const B& b) -> SettingValue { return b.config.global.resolution_m; }, "0.2",
       num("m", 0.02, 2.0, "lattice of the whole-map search")},
      {"localizer.recovery.found_margin", [](const B& b) -> SettingValue { return b.config.global.found_margin; },
       "0.03", num("", 0.0, 1.0, "score margin of the best place over every distinct rival")},
      {"localizer.recovery.min_score", [](const B& b) -> SettingValue { return b.config.global.min_score; }, "0.5",
       num("", 0.0, 1.0, "a best place below this score is no fix")},
  };
}

// segmentation (SegmentationConfig)
std::vector<LocalizerKey> segmentation_rows() {
  return {
      {"localizer.segmentation.max_missing_beams",
       [](const B& b) -> SettingValue { return double(b.config.segmentation.max_missing_beams); }, "2",
       whole(0, 1000, "more missing beams in a row break a cluster")},
      {"localizer.segmentation.breakpoint_lambda_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.segmentation.breakpoint_lambda_rad); }, "10",
       pos("deg", 0.0, 90.0, "λ of the adaptive breakpoint")},
      {"localizer.segmentation.breakpoint_sigma_m",
       [](const B& b) -> SettingValue { return b.config.segmentation.breakpoint_sigma_m; }, "0.02",
       num("m", 0.0, 1.0, "σ_ρ of the adaptive breakpoint")},
      {"localizer.segmentation.split_distance_m",
       [](const B& b) -> SettingValue { return b.config.segmentation.split_distance_m; }, "0.05",
       pos("m", 0.0, 1.0, "split and merge tolerance of a point from its line")},
      {"localizer.segmentation.min_points",
       [](const B& b) -> SettingValue { return double(b.config.segmentation.min_points); }, "7",
       whole(2, 10000, "shorter runs are dropped")},
      {"localizer.segmentation.min_length_m",
       [](const B& b) -> SettingValue { return b.config.segmentation.min_length_m; }, "0.2",
       num("m", 0.0, 100.0, "runs shorter than this (end to end) are dropped")},
  };
}

// linefit (LineFitConfig)
std::vector<LocalizerKey> linefit_rows() {
  return {
      {"localizer.linefit.range_sigma_m", [](const B& b) -> SettingValue { return b.config.linefit.range_sigma_m; },
       "0.02", pos("m", 0.0, 1.0, "σ of ε_ρ in the line fit's weights (eq 6)")},
      {"localizer.linefit.bearing_sigma_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.linefit.bearing_sigma_rad); }, "0.05",
       pos("deg", 0.0, 5.0, "σ of ε_β in the line fit's weights (eq 6)")},
      {"localizer.linefit.max_iterations",
       [](const B& b) -> SettingValue { return double(b.config.linefit.max_iterations); }, "20",
       whole(1, 1000, "re-weighting rounds")},
      {"localizer.linefit.tolerance_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.linefit.tolerance_rad); }, "0.001",
       pos("deg", 0.0, 1.0, "stop when the line's angle changes less")},
  };
}

// environment (EnvironmentConfig)
std::vector<LocalizerKey> environment_rows() {
  return {
      {"localizer.environment.varsigma", [](const B& b) -> SettingValue { return b.config.environment.varsigma; },
       "0.6", num("", 0.0, 1.0, "ς, threshold on ℑ = sin ψ (0.5: lines more than 30 deg apart)")},
      {"localizer.environment.d_m", [](const B& b) -> SettingValue { return b.config.environment.d_m; }, "0.5",
       num("m", 0.0, 100.0, "d, threshold on D = s ℑ")},
      {"localizer.environment.max_range_m", [](const B& b) -> SettingValue { return b.config.environment.max_range_m; },
       "8", pos("m", 0.0, 1000.0, "endpoints farther from the laser are not fitted")},
      {"localizer.environment.pairing",
       [](const B& b) -> SettingValue {
         return std::string(b.config.environment.pairing == localizer::LinePairing::kAllAdjacent ? "adjacent"
                                                                                                 : "longest");
       },
       "longest",
       pick({"adjacent", "longest"},
            "which line pairs are measured: all adjacent ones, or the longest and its neighbours")},
  };
}

// fusion (FusionConfig, its OdometryNoiseModel)
std::vector<LocalizerKey> fusion_rows() {
  return {
      {"localizer.fusion.p", [](const B& b) -> SettingValue { return b.config.fusion.p; }, "0.5",
       num("", 0.0, 1.0, "eq 10: weight of the CSM pose in a long straight scene")},
      {"localizer.fusion.odometry_translation_sigma_m_per_sqrt_m",
       [](const B& b) -> SettingValue { return b.config.fusion.odometry.translation_sigma_per_sqrt_m; }, "0.2",
       num("m/√m", 0.0, 10.0, "odometry noise along and across, per √(m travelled)")},
      {"localizer.fusion.odometry_rotation_sigma_deg_per_sqrt_m",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.fusion.odometry.rotation_sigma_per_sqrt_m); }, "3",
       num("deg/√m", 0.0, 100.0, "odometry heading noise per √(m travelled)")},
      {"localizer.fusion.odometry_rotation_sigma_rad_per_sqrt_rad",
       [](const B& b) -> SettingValue { return b.config.fusion.odometry.rotation_sigma_per_sqrt_rad; }, "0.3",
       num("rad/√rad", 0.0, 10.0, "odometry heading noise per √(rad turned)")},
      {"localizer.fusion.odometry_translation_floor_m",
       [](const B& b) -> SettingValue { return b.config.fusion.odometry.translation_floor_m; }, "0.02",
       num("m", 0.0, 1.0, "odometry translation noise floor per scan")},
      {"localizer.fusion.odometry_rotation_floor_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.fusion.odometry.rotation_floor_rad); }, "0.7",
       num("deg", 0.0, 10.0, "odometry rotation noise floor per scan")},
      {"localizer.fusion.csm_covariance_scale",
       [](const B& b) -> SettingValue { return b.config.fusion.csm_covariance_scale; }, "2",
       pos("", 0.0, 1e6, "R = scale · CSM covariance + floor²")},
      {"localizer.fusion.csm_translation_floor_m",
       [](const B& b) -> SettingValue { return b.config.fusion.csm_translation_floor_m; }, "0.01",
       num("m", 0.0, 1.0, "added to R's translation σ")},
      {"localizer.fusion.csm_rotation_floor_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.fusion.csm_rotation_floor_rad); }, "0.2",
       num("deg", 0.0, 10.0, "added to R's rotation σ")},
      {"localizer.fusion.initial_translation_sigma_m",
       [](const B& b) -> SettingValue { return b.config.fusion.initial_translation_sigma_m; }, "0.05",
       pos("m", 0.0, 10.0, "P at a known start, translation σ")},
      {"localizer.fusion.initial_rotation_sigma_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.fusion.initial_rotation_sigma_rad); }, "1",
       pos("deg", 0.0, 180.0, "P at a known start, rotation σ")},
  };
}

// ransac (RansacLineConfig)
std::vector<LocalizerKey> ransac_rows() {
  return {
      {"localizer.ransac.max_trials", [](const B& b) -> SettingValue { return double(b.config.ransac.max_trials); },
       "200", whole(1, 100000, "two-point draws per extracted line")},
      {"localizer.ransac.inlier_distance_m",
       [](const B& b) -> SettingValue { return b.config.ransac.inlier_distance_m; }, "0.05",
       pos("m", 0.0, 1.0, "a point this close to a line is an inlier")},
      {"localizer.ransac.min_inliers", [](const B& b) -> SettingValue { return double(b.config.ransac.min_inliers); },
       "8", whole(2, 10000, "a segment needs at least this many points")},
      {"localizer.ransac.max_point_gap_m", [](const B& b) -> SettingValue { return b.config.ransac.max_point_gap_m; },
       "0.5", pos("m", 0.0, 100.0, "consecutive inliers farther apart start a new run")},
      {"localizer.ransac.min_length_m", [](const B& b) -> SettingValue { return b.config.ransac.min_length_m; }, "0.2",
       num("m", 0.0, 100.0, "shorter runs are not segments")},
      {"localizer.ransac.max_lines", [](const B& b) -> SettingValue { return double(b.config.ransac.max_lines); }, "20",
       whole(1, 1000, "lines extracted at most per scan")},
      {"localizer.ransac.seed", [](const B& b) -> SettingValue { return double(b.config.ransac.seed); }, "7",
       whole(0, 2147483647, "one generator per scan is seeded from (seed, scan index)")},
  };
}

// icp (IcpConfig)
std::vector<LocalizerKey> icp_rows() {
  return {
      {"localizer.icp.max_iterations", [](const B& b) -> SettingValue { return double(b.config.icp.max_iterations); },
       "50", whole(1, 1000, "ICP iterations at most")},
      {"localizer.icp.max_correspondence_m",
       [](const B& b) -> SettingValue { return b.config.icp.max_correspondence_m; }, "0.5",
       pos("m", 0.0, 10.0, "endpoints farther from their surface cell are outliers")},
      {"localizer.icp.translation_tolerance_m",
       [](const B& b) -> SettingValue { return b.config.icp.translation_tolerance_m; }, "0.001",
       pos("m", 0.0, 1.0, "converged when a step moves less than this ...")},
      {"localizer.icp.rotation_tolerance_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.icp.rotation_tolerance_rad); }, "0.01",
       pos("deg", 0.0, 10.0, "... and turns less than this")},
      {"localizer.icp.degenerate_ratio", [](const B& b) -> SettingValue { return b.config.icp.degenerate_ratio; },
       "0.01", num("", 0.0, 1.0, "directions with eigenvalues below this times the largest are not updated")},
      {"localizer.icp.normal_radius_m", [](const B& b) -> SettingValue { return b.config.icp.normal_radius_m; }, "0.2",
       pos("m", 0.0, 10.0, "PCA neighbourhood of a surface cell's normal")},
      {"localizer.icp.max_flatness", [](const B& b) -> SettingValue { return b.config.icp.max_flatness; }, "0.2",
       num("", 0.0, 1.0, "PCA λ_min/λ_max above this: a corner, no normal")},
      {"localizer.icp.min_inliers", [](const B& b) -> SettingValue { return double(b.config.icp.min_inliers); }, "20",
       whole(1, 100000, "fewer correspondences: no update")},
      {"localizer.icp.measurement_sigma_m", [](const B& b) -> SettingValue { return b.config.icp.measurement_sigma_m; },
       "0.05", pos("m", 0.0, 10.0, "σ of a point-to-line residual, for the covariance")},
      {"localizer.icp.prior_point_sigma_m", [](const B& b) -> SettingValue { return b.config.icp.prior_point_sigma_m; },
       "0.1", pos("m", 0.0, 10.0, "σ of the motion prior as a point residual")},
      {"localizer.icp.measurement_sigma_deg",
       [](const B& b) -> SettingValue { return rad_to_deg(b.config.icp.measurement_sigma_rad); }, "1",
       pos("deg", 0.0, 90.0, "σ of the rotation measurement")},
  };
}

}  // namespace

// THE KEY TABLE. One row per key of the `localizer:` block that read_localizer (localizer_reader.cpp)
// accepts: the dotted name, a getter in YAML units (rad_to_deg for *_deg keys), an example value
// (legal, unlike the default) and the spec (type, unit, range, doc) the reader checks against. A new
// config field that the reader learns needs a row here too: the reader's YamlMap refuses to read a
// key without one (logic_error), and the key table tests (tests/test_yaml_keys.cpp) fail.
const std::vector<LocalizerKey>& localizer_keys() {
  static const std::vector<LocalizerKey> keys = [] {
    std::vector<LocalizerKey> all;
    for (auto rows : {top_rows, csm_rows, gate_rows, odometry_check_rows, recovery_rows, segmentation_rows,
                      linefit_rows, environment_rows, fusion_rows, ransac_rows, icp_rows})
      for (auto& row : rows()) all.push_back(std::move(row));
    return all;
  }();
  return keys;
}

namespace {

struct Section {
  const char* name;
  const char* title;
};

// The sections in the order of read_localizer.
constexpr Section kSections[] = {
    {"csm", "Correlative scan matching (Algorithm 1): the tracking search"},
    {"segmentation", "Scan segmentation into line runs (adaptive breakpoints, split and merge)"},
    {"linefit", "Weighted line fitting (eq 6)"},
    {"environment", "The long-straight decision (ℑ = sin ψ, D = s ℑ)"},
    {"fusion", "Pose fusion of CSM and odometry (eq 10) and the filter's noise"},
    {"ransac", "RANSAC line extraction (icp_ransac)"},
    {"icp", "Point-to-line ICP (icp_ransac)"},
    {"gate", "The tracking gate: rejected, lost and found"},
    {"odometry_check", "The odometry check: out of reach, disagreeing with the scan, suspect"},
    {"recovery", "Recovery by the whole-map search while lost"},
};

// The row's spec with its name (the last part of the key) and the default of a fresh block.
K full_spec(const LocalizerKey& row, const std::string& name) {
  K k = row.spec;
  k.name = name;
  k.example = row.example;
  const SettingValue v = row.get(LocalizerBlock{});
  if (const double* d = std::get_if<double>(&v)) k.default_number = *d;
  if (const bool* b = std::get_if<bool>(&v)) k.default_text = *b ? "true" : "false";
  if (const std::string* s = std::get_if<std::string>(&v)) k.default_text = *s;
  return k;
}

struct LocalizerBlocks {
  std::vector<config::KeyBlock> sections;
  config::KeyBlock top;
};

LocalizerBlocks make_blocks() {
  LocalizerBlocks out;
  out.top = {"localizer", "The localizer's settings (every key also as --set localizer.KEY=VALUE)", {}};
  for (const Section& s : kSections) out.sections.push_back({std::string("localizer.") + s.name, s.title, {}});
  for (const LocalizerKey& row : localizer_keys()) {
    const std::string path = row.key.substr(std::string("localizer.").size());
    const std::size_t dot = path.find('.');
    if (dot == std::string::npos) {
      out.top.keys.push_back(full_spec(row, path));
      continue;
    }
    for (auto& block : out.sections)
      if (block.id == "localizer." + path.substr(0, dot)) block.keys.push_back(full_spec(row, path.substr(dot + 1)));
  }
  for (std::size_t i = 0; i < out.sections.size(); ++i) {
    const K& first = out.sections[i].keys.front();
    out.top.keys.push_back(K::map(kSections[i].name, out.sections[i])
                               .about(kSections[i].title)
                               .eg("{" + first.name + ": " + first.example + "}"));
  }
  return out;
}

}  // namespace

const config::KeyBlock& localizer_block() {
  static const LocalizerBlocks blocks = make_blocks();
  return blocks.top;
}

}  // namespace hallway::harness
