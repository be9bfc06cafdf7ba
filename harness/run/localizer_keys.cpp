// The bindings of the `localizer:` block (localizer_settings.h): one line per key, in table order
// (the order of `localizer_config` in metrics.json); localizer_check_keys.cpp holds odometry_check's.
#include "harness/run/localizer_key_rows.h"
#include "harness/run/localizer_settings.h"

namespace hallway::harness {
namespace {

using B = LocalizerBlock;
using C = localizer::LocalizerConfig;
using K = config::KeySpec;

using localizer::CsmConfig;
using localizer::EnvironmentConfig;
using localizer::FusionConfig;
using localizer::GateConfig;
using localizer::GlobalSearchConfig;
using localizer::IcpConfig;
using localizer::LikelihoodFieldConfig;
using localizer::LineFitConfig;
using localizer::OdometryNoiseModel;
using localizer::RansacLineConfig;
using localizer::RecoveryConfig;
using localizer::SegmentationConfig;

using key_rows::bind;
using key_rows::bind_block;
using key_rows::flag;
using key_rows::num;
using key_rows::pick;
using key_rows::pos;
using key_rows::whole;

std::vector<LocalizerKey> top_rows() {
  return {
      bind_block("map_resolution_m", "0.1",
                 num("m", 0.005, 1.0, "cell size of the localizer's map (a replay's --resolution)"),
                 &B::map_resolution_m),
      bind("likelihood_sigma_m", "0.15",
           pos("m", 0.0, 0.5,
               "σ of the likelihood field's Gaussian smear; at most 0.5 m, since a flatter field leaves the branch and "
               "bound nothing to prune"),
           &C::field, &LikelihoodFieldConfig::sigma_m),
      bind("refinement_sigma_m", "0.05",
           num("m", 0.0, 0.5,
               "σ of the sharper smear that the sub-cell refinement reads (csm.refine); 0: one cell of the map"),
           &C::field, &LikelihoodFieldConfig::refinement_sigma_m),
  };
}

// csm (CsmConfig)
std::vector<LocalizerKey> csm_rows() {
  return {
      bind("csm.linear_window_m", "0.4", num("m", 0.0, 5.0, "± search window in x and in y around the prediction"),
           &C::csm, &CsmConfig::linear_window_m),
      bind("csm.angular_window_deg", "10", num("deg", 0.0, 180.0, "± search window around the predicted heading"),
           &C::csm, &CsmConfig::angular_window_rad),
      bind("csm.angular_step_deg", "0.5",
           num("deg", 0.0, 10.0,
               "heading step of the search; 0: automatic (resolution / farthest endpoint range, clamped)"),
           &C::csm, &CsmConfig::angular_step_rad),
      bind("csm.min_angular_step_deg", "0.25",
           num("deg", 0.01, 10.0, "the smallest automatic heading step (and the work bound's step)"), &C::csm,
           &CsmConfig::min_angular_step_rad),
      bind("csm.coarse_cells", "16",
           whole(
               2, 64,
               "block edge of the lowest-resolution table, cells (rounded up to 2^n); at least 2, since one cell is an "
               "exhaustive search"),
           &C::csm, &CsmConfig::coarse_cells),
      bind("csm.rotation_group", "4", whole(1, 64, "headings sharing one top-level bound"), &C::csm,
           &CsmConfig::rotation_group),
      bind("csm.score_to_log_likelihood", "25", pos("", 0.0, 1e4, "covariance: log p = this · (mean score − best)"),
           &C::csm, &CsmConfig::score_to_log_likelihood),
      bind("csm.covariance_points", "48", whole(1, 65536, "endpoints (evenly spaced) scored for the covariance"),
           &C::csm, &CsmConfig::covariance_points),
      bind("csm.search_voxel_cells", "2",
           num("cells", 0.0, 64.0,
               "the search scores one endpoint per voxel of this edge (cells of the map); the refinement and the score "
               "keep every endpoint; 0: every endpoint"),
           &C::csm, &CsmConfig::search_voxel_cells),
      bind("csm.prior_weight", "0", num("", 0.0, 1e4, "weight of the motion prior (eq 2) in the match score; 0: none"),
           &C::csm, &CsmConfig::prior_weight),
      bind(
          "csm.prior_cap_sigma", "3",
          num("", 0.0, 100.0,
              "the robust prior: eq 2's penalty capped at that of a pose this many σ from the prediction; 0: uncapped"),
          &C::csm, &CsmConfig::prior_cap_sigma),
      bind("csm.refine", "false", flag("sub-cell refinement of the lattice winner"), &C::csm, &CsmConfig::refine),
  };
}

// gate (GateConfig, tracking.h)
std::vector<LocalizerKey> gate_rows() {
  return {
      bind("gate.min_score", "0.4", num("", 0.0, 1.0, "a match below this mean endpoint likelihood is rejected"),
           &C::gate, &GateConfig::min_score),
      bind("gate.min_matching_rate", "0.5",
           num("", 0.0, 1.0, "a match with fewer endpoints within one cell of an occupied cell is rejected"), &C::gate,
           &GateConfig::min_matching_rate),
      bind("gate.max_translation_sigma_m", "1", pos("m", 0.0, 100.0, "a match with a larger translation σ is rejected"),
           &C::gate, &GateConfig::max_translation_sigma_m),
      bind("gate.max_mahalanobis", "3",
           pos("", 0.0, 1e6, "a jump farther than this against P⁻ + R (√χ², 3 dof) is rejected"), &C::gate,
           &GateConfig::max_mahalanobis),
      bind("gate.lost_after_rejections", "5",
           whole(1, 1000000, "consecutive rejected scans after which the variant is lost"), &C::gate,
           &GateConfig::lost_after_rejections),
      bind("gate.lost_translation_sigma_m", "1",
           pos("m", 0.0, 100.0, "predicted translation σ beyond which the variant is lost"), &C::gate,
           &GateConfig::lost_translation_sigma_m),
      bind("gate.lost_linear_window_m", "1", pos("m", 0.0, 10.0, "± search window in x and y while lost"), &C::gate,
           &GateConfig::lost_linear_window_m),
      bind("gate.lost_angular_window_deg", "30", pos("deg", 0.0, 180.0, "± heading window while lost"), &C::gate,
           &GateConfig::lost_angular_window_rad),
      bind("gate.found_margin", "0.2", num("", 0.0, 1.0, "found: score and matching rate this much above the minimums"),
           &C::gate, &GateConfig::found_margin),
      bind("gate.found_after_scans", "5", whole(1, 1000, "consecutive agreeing candidates that make a fix"), &C::gate,
           &GateConfig::found_after_scans),
      bind("gate.found_agreement_m", "0.2",
           pos("m", 0.0, 10.0, "candidates agree through the odometry within this translation"), &C::gate,
           &GateConfig::found_agreement_m),
      bind("gate.found_agreement_deg", "5", pos("deg", 0.0, 180.0, "... and within this rotation"), &C::gate,
           &GateConfig::found_agreement_rad),
  };
}

// recovery (RecoveryConfig, tracking.h) and its whole-map search (GlobalSearchConfig)
std::vector<LocalizerKey> recovery_rows() {
  return {
      bind("recovery.enabled", "false", flag("a lost variant asks the whole-map search (when it has one)"),
           &C::recovery, &RecoveryConfig::enabled),
      bind("recovery.history_scans", "20", whole(0, 1000, "scans before the current one joined into the query"),
           &C::recovery, &RecoveryConfig::history_scans),
      bind("recovery.every_scans", "10", whole(1, 100000, "while lost, one search every this many scans"), &C::recovery,
           &RecoveryConfig::every_scans),
      bind("recovery.check_every_scans", "25",
           whole(0, 1000000, "while tracking, a whole-map check every this many scans; 0: never"), &C::recovery,
           &RecoveryConfig::check_every_scans),
      bind("recovery.confirm_lost_fixes", "true",
           flag("while lost after tracking, a fix counts only when the next search confirms it through the odometry"),
           &C::recovery, &RecoveryConfig::confirm_lost_fixes),
      bind("recovery.search_resolution_m", "0.2", num("m", 0.02, 2.0, "lattice of the whole-map search"), &C::global,
           &GlobalSearchConfig::resolution_m),
      bind("recovery.found_margin", "0.03",
           num("", 0.0, 1.0, "score margin of the best place over every distinct rival"), &C::global,
           &GlobalSearchConfig::found_margin),
      bind("recovery.min_score", "0.5", num("", 0.0, 1.0, "a best place below this score is no fix"), &C::global,
           &GlobalSearchConfig::min_score),
      bind("recovery.max_search_nodes", "500000",
           whole(1000, 1e9,
                 "work of one whole-map search past its top level (bounds and poses scored); a search stopped there "
                 "counts the places it left as a rival"),
           &C::global, &GlobalSearchConfig::max_search_nodes),
  };
}

// segmentation (SegmentationConfig)
std::vector<LocalizerKey> segmentation_rows() {
  return {
      bind("segmentation.max_missing_beams", "2", whole(0, 1000, "more missing beams in a row break a cluster"),
           &C::segmentation, &SegmentationConfig::max_missing_beams),
      bind("segmentation.breakpoint_lambda_deg", "10", pos("deg", 0.0, 90.0, "λ of the adaptive breakpoint"),
           &C::segmentation, &SegmentationConfig::breakpoint_lambda_rad),
      bind("segmentation.breakpoint_sigma_m", "0.02", num("m", 0.0, 1.0, "σ_ρ of the adaptive breakpoint"),
           &C::segmentation, &SegmentationConfig::breakpoint_sigma_m),
      bind("segmentation.split_distance_m", "0.05",
           pos("m", 0.0, 1.0, "split and merge tolerance of a point from its line"), &C::segmentation,
           &SegmentationConfig::split_distance_m),
      bind("segmentation.min_points", "7", whole(2, 10000, "shorter runs are dropped"), &C::segmentation,
           &SegmentationConfig::min_points),
      bind("segmentation.min_length_m", "0.2", num("m", 0.0, 100.0, "runs shorter than this (end to end) are dropped"),
           &C::segmentation, &SegmentationConfig::min_length_m),
  };
}

// linefit (LineFitConfig)
std::vector<LocalizerKey> linefit_rows() {
  return {
      bind("linefit.range_sigma_m", "0.02", pos("m", 0.0, 1.0, "σ of ε_ρ in the line fit's weights (eq 6)"),
           &C::linefit, &LineFitConfig::range_sigma_m),
      bind("linefit.bearing_sigma_deg", "0.05", pos("deg", 0.0, 5.0, "σ of ε_β in the line fit's weights (eq 6)"),
           &C::linefit, &LineFitConfig::bearing_sigma_rad),
      bind("linefit.max_iterations", "20", whole(1, 1000, "re-weighting rounds"), &C::linefit,
           &LineFitConfig::max_iterations),
      bind("linefit.tolerance_deg", "0.001", pos("deg", 0.0, 1.0, "stop when the line's angle changes less"),
           &C::linefit, &LineFitConfig::tolerance_rad),
  };
}

// environment (EnvironmentConfig)
std::vector<LocalizerKey> environment_rows() {
  return {
      bind("environment.varsigma", "0.6",
           num("", 0.0, 1.0, "ς, threshold on ℑ = sin ψ (0.5: lines more than 30 deg apart)"), &C::environment,
           &EnvironmentConfig::varsigma),
      bind("environment.d_m", "0.5", num("m", 0.0, 100.0, "d, threshold on D = s ℑ"), &C::environment,
           &EnvironmentConfig::d_m),
      bind("environment.max_range_m", "8", pos("m", 0.0, 1000.0, "endpoints farther from the laser are not fitted"),
           &C::environment, &EnvironmentConfig::max_range_m),
      bind("environment.pairing", "longest",
           pick({"adjacent", "longest"},
                "which line pairs are measured: all adjacent ones, or the longest and its neighbours"),
           &C::environment, &EnvironmentConfig::pairing),
  };
}

// fusion (FusionConfig, its OdometryNoiseModel)
std::vector<LocalizerKey> fusion_rows() {
  return {
      bind("fusion.p", "0.5", num("", 0.0, 1.0, "eq 10: weight of the CSM pose in a long straight scene"), &C::fusion,
           &FusionConfig::p),
      bind("fusion.odometry_translation_sigma_m_per_sqrt_m", "0.2",
           num("m/√m", 0.0, 10.0, "odometry noise along and across, per √(m travelled)"), &C::fusion,
           &FusionConfig::odometry, &OdometryNoiseModel::translation_sigma_per_sqrt_m),
      bind("fusion.odometry_rotation_sigma_deg_per_sqrt_m", "3",
           num("deg/√m", 0.0, 100.0, "odometry heading noise per √(m travelled)"), &C::fusion, &FusionConfig::odometry,
           &OdometryNoiseModel::rotation_sigma_per_sqrt_m),
      bind("fusion.odometry_rotation_sigma_rad_per_sqrt_rad", "0.3",
           num("rad/√rad", 0.0, 10.0, "odometry heading noise per √(rad turned)"), &C::fusion, &FusionConfig::odometry,
           &OdometryNoiseModel::rotation_sigma_per_sqrt_rad),
      bind("fusion.odometry_translation_floor_m", "0.02",
           num("m", 0.0, 1.0, "odometry translation noise floor per scan"), &C::fusion, &FusionConfig::odometry,
           &OdometryNoiseModel::translation_floor_m),
      bind("fusion.odometry_rotation_floor_deg", "0.7", num("deg", 0.0, 10.0, "odometry rotation noise floor per scan"),
           &C::fusion, &FusionConfig::odometry, &OdometryNoiseModel::rotation_floor_rad),
      bind("fusion.csm_covariance_scale", "2", pos("", 0.0, 1e6, "R = scale · CSM covariance + floor²"), &C::fusion,
           &FusionConfig::csm_covariance_scale),
      bind("fusion.csm_translation_floor_m", "0.01", num("m", 0.0, 1.0, "added to R's translation σ"), &C::fusion,
           &FusionConfig::csm_translation_floor_m),
      bind("fusion.csm_rotation_floor_deg", "0.2", num("deg", 0.0, 10.0, "added to R's rotation σ"), &C::fusion,
           &FusionConfig::csm_rotation_floor_rad),
      bind("fusion.initial_translation_sigma_m", "0.05", pos("m", 0.0, 10.0, "P at a known start, translation σ"),
           &C::fusion, &FusionConfig::initial_translation_sigma_m),
      bind("fusion.initial_rotation_sigma_deg", "1", pos("deg", 0.0, 180.0, "P at a known start, rotation σ"),
           &C::fusion, &FusionConfig::initial_rotation_sigma_rad),
  };
}

// ransac (RansacLineConfig)
std::vector<LocalizerKey> ransac_rows() {
  return {
      bind("ransac.max_trials", "200", whole(1, 100000, "two-point draws per extracted line"), &C::ransac,
           &RansacLineConfig::max_trials),
      bind("ransac.inlier_distance_m", "0.05", pos("m", 0.0, 1.0, "a point this close to a line is an inlier"),
           &C::ransac, &RansacLineConfig::inlier_distance_m),
      bind("ransac.min_inliers", "8", whole(2, 10000, "a segment needs at least this many points"), &C::ransac,
           &RansacLineConfig::min_inliers),
      bind("ransac.max_point_gap_m", "0.5", pos("m", 0.0, 100.0, "consecutive inliers farther apart start a new run"),
           &C::ransac, &RansacLineConfig::max_point_gap_m),
      bind("ransac.min_length_m", "0.2", num("m", 0.0, 100.0, "shorter runs are not segments"), &C::ransac,
           &RansacLineConfig::min_length_m),
      bind("ransac.max_lines", "20", whole(1, 1000, "lines extracted at most per scan"), &C::ransac,
           &RansacLineConfig::max_lines),
      bind("ransac.seed", "7", whole(0, 2147483647, "one generator per scan is seeded from (seed, scan index)"),
           &C::ransac, &RansacLineConfig::seed),
  };
}

// icp (IcpConfig)
std::vector<LocalizerKey> icp_rows() {
  return {
      bind("icp.max_iterations", "50", whole(1, 1000, "ICP iterations at most"), &C::icp, &IcpConfig::max_iterations),
      bind("icp.max_correspondence_m", "0.5",
           pos("m", 0.0, 10.0, "endpoints farther from their surface cell are outliers"), &C::icp,
           &IcpConfig::max_correspondence_m),
      bind("icp.translation_tolerance_m", "0.001", pos("m", 0.0, 1.0, "converged when a step moves less than this ..."),
           &C::icp, &IcpConfig::translation_tolerance_m),
      bind("icp.rotation_tolerance_deg", "0.01", pos("deg", 0.0, 10.0, "... and turns less than this"), &C::icp,
           &IcpConfig::rotation_tolerance_rad),
      bind("icp.degenerate_ratio", "0.01",
           num("", 0.0, 1.0, "directions with eigenvalues below this times the largest are not updated"), &C::icp,
           &IcpConfig::degenerate_ratio),
      bind("icp.normal_radius_m", "0.2", pos("m", 0.0, 10.0, "PCA neighbourhood of a surface cell's normal"), &C::icp,
           &IcpConfig::normal_radius_m),
      bind("icp.max_flatness", "0.2", num("", 0.0, 1.0, "PCA λ_min/λ_max above this: a corner, no normal"), &C::icp,
           &IcpConfig::max_flatness),
      bind("icp.min_inliers", "20", whole(1, 100000, "fewer correspondences: no update"), &C::icp,
           &IcpConfig::min_inliers),
      bind("icp.measurement_sigma_m", "0.05", pos("m", 0.0, 10.0, "σ of a point-to-line residual, for the covariance"),
           &C::icp, &IcpConfig::measurement_sigma_m),
      bind("icp.prior_point_sigma_m", "0.1", pos("m", 0.0, 10.0, "σ of the motion prior as a point residual"), &C::icp,
           &IcpConfig::prior_point_sigma_m),
      bind("icp.measurement_sigma_deg", "1", pos("deg", 0.0, 90.0, "σ of the rotation measurement"), &C::icp,
           &IcpConfig::measurement_sigma_rad),
  };
}

}  // namespace

// THE KEY TABLE: every key of the `localizer:` block, each bound once (localizer_key_rows.h). A new
// key is one bind(...) line in its section's rows; the reader, metrics.json's record, the docs, the
// schemas and the defaults test follow from it.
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
