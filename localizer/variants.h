// The named localizer variants of the design, built from one config:
//   odometry     dead reckoning only
//   csm          CSM tracking (Algorithm 1) from the odometry prediction, the paper's baseline
//   csm_linefit  the paper's method (Algorithms 1-3): CSM, weighted line fitting and eqs 7-9 judge
//                the scene; feature-rich: the CSM pose; long straight: eq 10 between the CSM pose
//                and the odometry prediction
//   icp_ransac   the paper's Table 5 comparison: point-to-line ICP against the map, RANSAC lines
//                for eqs 7-9, the same fusion rule
//   csm_info     ours: CSM fused with the odometry prediction by information (Kalman gain from
//                CsmResult::covariance and an odometry noise model) in every scan, so odometry
//                fills in only the directions the scan leaves open; it reports the weighted-line
//                judgement of the scene but does not use it
//
// Every matching variant keeps a Tracker (tracking.h): the prediction's covariance is eq 2's prior of
// the CSM search, each match passes the gate or the scan is rejected (the prediction is kept), and
// a variant that keeps rejecting is lost and widens its search until a match passes with margin.
// How each variant makes its posterior from an accepted match: make_localizer below.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "correlative_scan_matcher.h"
#include "environment_measure.h"
#include "global_localization.h"
#include "icp_matcher.h"
#include "likelihood_field.h"
#include "localizer.h"
#include "pose_fusion.h"
#include "ransac_line_fit.h"
#include "scan_segmentation.h"
#include "tracking.h"
#include "weighted_line_fit.h"

namespace hallway::localizer {

struct LocalizerConfig {
  LikelihoodFieldConfig field;
  CsmConfig csm;
  SegmentationConfig segmentation;  // csm_linefit, csm_info (weighted lines)
  LineFitConfig linefit;
  RansacLineConfig ransac;        // icp_ransac
  EnvironmentConfig environment;  // ς, d, horizon; all variants that judge the scene
  FusionConfig fusion;            // p of eq 10; the information-weighted fusion of csm_info
  IcpConfig icp;
  GateConfig gate;                     // the gate and the lost/found rule of every matching variant (tracking.h)
  OdometryCheckConfig odometry_check;  // the odometry check and the suspect state (tracking.h)
  RecoveryConfig recovery;             // whole-map search while lost (tracking.h, global_localization.h)
  GlobalSearchConfig global;           // that search's settings
};

// Names accepted by make_localizer, in the order reports list them.
const std::vector<std::string>& variant_names();
bool is_variant_name(const std::string& name);

// How each variant makes its posterior from an accepted match:
//   csm          the match, with the match's covariance R
//   csm_linefit  Algorithm 3 (the match, or eq 10 in a long straight scene), with R
//   icp_ransac   the ICP pose (from the prediction with eq 2's prior), with ICP's σ² H⁻¹ covariance;
//                the gate reads ICP's inlier rate as score. While lost, a wide CSM search makes the
//                candidates (ICP cannot search) and tracking resumes from the found CSM pose
//   csm_info     the Kalman update of the prediction by the match; the prior picks the match's cell,
//                but the sub-cell refinement inside it is the likelihood's alone, so that the Kalman
//                update does not count the prior twice
// While lost, every variant's candidate is the raw match: eq 10 or a Kalman blend with a prediction
// known to be off would drag the candidate along with the odometry. The CSM-based variants (csm,
// csm_linefit, csm_info) also ask the whole-map search while lost (tracking.h, Recovery), and so
// can start without a pose; icp_ransac, the paper's comparison, does not (variants.cpp says why).
//
// The field (and global, the whole-map search of recovery, or null for none) must outlive the
// returned localizer; global is shared by the variants of one run (one thread). Throws
// std::invalid_argument on an unknown name.
std::unique_ptr<Localizer> make_localizer(const std::string& name, const LocalizerConfig& config,
                                          const LikelihoodField& field, const GlobalLocalizer* global = nullptr);

}  // namespace hallway::localizer
