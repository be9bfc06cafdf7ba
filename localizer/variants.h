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
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "localizer/correlative_scan_matcher.h"
#include "localizer/environment_measure.h"
#include "localizer/icp_matcher.h"
#include "localizer/likelihood_field.h"
#include "localizer/localizer.h"
#include "localizer/pose_fusion.h"
#include "localizer/ransac_line_fit.h"
#include "localizer/scan_segmentation.h"
#include "localizer/weighted_line_fit.h"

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
};

// Names accepted by make_localizer, in the order reports list them.
const std::vector<std::string>& variant_names();
bool is_variant_name(const std::string& name);

// The field must outlive the returned localizer. Throws std::invalid_argument on an unknown name.
std::unique_ptr<Localizer> make_localizer(const std::string& name, const LocalizerConfig& config,
                                          const LikelihoodField& field);

}  // namespace hallway::localizer
