#include "localizer/variants.h"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace hallway::localizer {
namespace {

// Dead reckoning: the start pose composed with the odometry since the start.
class OdometryLocalizer final : public Localizer {
 public:
  const std::string& name() const override { return name_; }
  void reset(const Pose2& T_map_base, const Pose2& odom) override { predictor_.reset(T_map_base, odom); }
  Estimate update(const LaserScan&, const Pose2& odom) override { return {predictor_.predict(odom)}; }

 private:
  std::string name_ = "odometry";
  OdometryPredictor predictor_;
};

// The paper's baseline: CSM tracking (Algorithm 1) from the odometry prediction, with no regard
// to the environment.
class CsmLocalizer final : public Localizer {
 public:
  CsmLocalizer(const LikelihoodField& field, const CsmConfig& config) : matcher_(field, config) {}
  const std::string& name() const override { return name_; }
  void reset(const Pose2& T_map_base, const Pose2& odom) override { predictor_.reset(T_map_base, odom); }
  Estimate update(const LaserScan& scan, const Pose2& odom) override {
    const CsmResult r = matcher_.match(scan, predictor_.predict(odom));
    predictor_.commit(r.pose, odom);
    Estimate e;
    e.pose = r.pose;
    e.score = r.score;
    return e;
  }

 private:
  std::string name_ = "csm";
  CorrelativeScanMatcher matcher_;
  OdometryPredictor predictor_;
};

Estimate estimate_of(const Pose2& pose, const EnvironmentMeasure& env, double score) {
  Estimate e;
  e.pose = pose;
  e.long_straight = env.long_straight;
  e.env_measure = env.env_measure;
  e.env_distance = env.env_distance_m;
  e.score = score;
  return e;
}

// The paper's method (Algorithms 1-3). Algorithm 3 runs CSM in both branches (eq 10 needs the CSM
// pose), so the order is: predict, CSM, judge the scene, choose or fuse.
class CsmLineFitLocalizer final : public Localizer {
 public:
  CsmLineFitLocalizer(const LikelihoodField& field, const LocalizerConfig& config)
      : config_(config), matcher_(field, config.csm) {}
  const std::string& name() const override { return name_; }
  void reset(const Pose2& T_map_base, const Pose2& odom) override { predictor_.reset(T_map_base, odom); }
  Estimate update(const LaserScan& scan, const Pose2& odom) override {
    const Pose2 predicted = predictor_.predict(odom);
    const CsmResult csm = matcher_.match(scan, predicted);  // Algorithm 1
    const EnvironmentMeasure env =                          // Algorithm 3 lines 2-3
        evaluate_scene_weighted(scan, config_.segmentation, config_.linefit, config_.environment);
    const Pose2 pose = env.long_straight ? fuse_eq10(csm.pose, predicted, config_.fusion.p)  // eq 10
                                         : csm.pose;
    predictor_.commit(pose, odom);
    return estimate_of(pose, env, csm.score);
  }

 private:
  std::string name_ = "csm_linefit";
  LocalizerConfig config_;
  CorrelativeScanMatcher matcher_;
  OdometryPredictor predictor_;
};

// Table 5's comparison: ICP in place of CSM, RANSAC in place of the weighted fit, same rule. The
// RANSAC generator is seeded per scan from (ransac.seed, scan index), so a scan's lines do not
// depend on what came before. Score: the ICP inlier rate.
class IcpRansacLocalizer final : public Localizer {
 public:
  IcpRansacLocalizer(const LikelihoodField& field, const LocalizerConfig& config)
      : config_(config), icp_(field, config.icp) {}
  const std::string& name() const override { return name_; }
  void reset(const Pose2& T_map_base, const Pose2& odom) override {
    predictor_.reset(T_map_base, odom);
    scan_index_ = 0;
  }
  Estimate update(const LaserScan& scan, const Pose2& odom) override {
    const Pose2 predicted = predictor_.predict(odom);
    const IcpResult icp = icp_.match(scan, predicted);
    std::seed_seq seq{config_.ransac.seed, scan_index_++};
    std::mt19937 rng(seq);
    const EnvironmentMeasure env = evaluate_scene_ransac(scan, config_.ransac, config_.environment, rng);
    const Pose2 pose = env.long_straight ? fuse_eq10(icp.pose, predicted, config_.fusion.p) : icp.pose;
    predictor_.commit(pose, odom);
    return estimate_of(pose, env, icp.inlier_rate);
  }

 private:
  std::string name_ = "icp_ransac";
  LocalizerConfig config_;
  IcpMatcher icp_;
  OdometryPredictor predictor_;
  std::uint32_t scan_index_ = 0;
};

// Ours: every scan, a Kalman update of the odometry prediction by the CSM pose with the CSM
// covariance (pose_fusion.h). No threshold and no p: the gain is large across a corridor and
// small along a bare one, and changes smoothly as features come into view.
class CsmInfoLocalizer final : public Localizer {
 public:
  CsmInfoLocalizer(const LikelihoodField& field, const LocalizerConfig& config)
      : config_(config), matcher_(field, config.csm) {}
  const std::string& name() const override { return name_; }
  void reset(const Pose2& T_map_base, const Pose2& odom) override {
    predictor_.reset(T_map_base, odom);
    belief_.pose = T_map_base;
    const double st = config_.fusion.initial_translation_sigma_m, sr = config_.fusion.initial_rotation_sigma_rad;
    belief_.covariance = Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal();
  }
  Estimate update(const LaserScan& scan, const Pose2& odom) override {
    const Pose2 increment = between(predictor_.last(), predictor_.predict(odom));
    const GaussianPose predicted =
        propagate(belief_, increment, odometry_increment_covariance(increment, config_.fusion.odometry));
    const CsmResult csm = matcher_.match(scan, predicted.pose);
    if (csm.ok)
      belief_ = fuse_information(predicted, csm.pose, csm_measurement_covariance(csm.covariance, config_.fusion)).fused;
    else
      belief_ = predicted;
    const EnvironmentMeasure env =
        evaluate_scene_weighted(scan, config_.segmentation, config_.linefit, config_.environment);
    predictor_.commit(belief_.pose, odom);
    return estimate_of(belief_.pose, env, csm.score);
  }

 private:
  std::string name_ = "csm_info";
  LocalizerConfig config_;
  CorrelativeScanMatcher matcher_;
  OdometryPredictor predictor_;
  GaussianPose belief_;
};

}  // namespace

const std::vector<std::string>& variant_names() {
  static const std::vector<std::string> names{"odometry", "csm", "csm_linefit", "icp_ransac", "csm_info"};
  return names;
}

bool is_variant_name(const std::string& name) {
  const auto& names = variant_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::unique_ptr<Localizer> make_localizer(const std::string& name, const LocalizerConfig& config,
                                          const LikelihoodField& field) {
  if (name == "odometry") return std::make_unique<OdometryLocalizer>();
  if (name == "csm") return std::make_unique<CsmLocalizer>(field, config.csm);
  if (name == "csm_linefit") return std::make_unique<CsmLineFitLocalizer>(field, config);
  if (name == "icp_ransac") return std::make_unique<IcpRansacLocalizer>(field, config);
  if (name == "csm_info") return std::make_unique<CsmInfoLocalizer>(field, config);
  throw std::invalid_argument("unknown localizer variant '" + name + "'");
}

}  // namespace hallway::localizer
