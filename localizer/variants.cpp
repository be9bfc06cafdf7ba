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
  Estimate update(const LaserScan&, const Pose2& odom) override {
    Estimate e;
    e.pose = predictor_.predict(odom);
    return e;
  }

 private:
  std::string name_ = "odometry";
  OdometryPredictor predictor_;
};

Eigen::Matrix3d initial_covariance(const FusionConfig& f) {
  const double st = f.initial_translation_sigma_m, sr = f.initial_rotation_sigma_rad;
  return Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal();
}

// One CSM match from the tracker's prediction with eq 2's prior (and the wide window while lost),
// as gate evidence with R = csm_measurement_covariance.
struct CsmStep {
  CsmResult result;
  MatchEvidence evidence;
};

// The odometry check's match of the likelihood alone, in the tracker's window, when it wants one
// (points: the scan's endpoints in the base frame, for the matching rate).
void add_likelihood_match(const CorrelativeScanMatcher& matcher, const Tracker& tracker, const LaserScan& scan,
                          const std::vector<Eigen::Vector2d>& points, const FusionConfig& fusion,
                          MatchEvidence& evidence) {
  if (!tracker.wants_likelihood_match(evidence)) return;
  MatchOptions plain = tracker.match_options();
  plain.prior_covariance = nullptr;
  const CsmResult likelihood = matcher.match(scan, tracker.predicted().pose, plain);
  evidence.likelihood = {likelihood.ok, likelihood.pose, csm_measurement_covariance(likelihood.covariance, fusion),
                         likelihood.ok ? matching_rate(matcher.field(), points, likelihood.pose) : 0.0};
}

CsmStep csm_step(const CorrelativeScanMatcher& matcher, const Tracker& tracker, const LaserScan& scan,
                 const FusionConfig& fusion, bool prior_in_refinement = true) {
  CsmStep step;
  MatchOptions options = tracker.match_options();
  options.prior_in_refinement = prior_in_refinement;
  step.result = matcher.match(scan, tracker.predicted().pose, options);
  // The gate's matching rate, computed here for CSM as for ICP (the matcher returns only what it found).
  const std::vector<Eigen::Vector2d> points = scan_points_in_base(scan);
  const double rate = step.result.ok ? matching_rate(matcher.field(), points, step.result.pose) : 0.0;
  step.evidence = {step.result.ok, step.result.pose, step.result.score, rate,
                   csm_measurement_covariance(step.result.covariance, fusion)};
  step.evidence.endpoints = int(points.size());
  if (tracker.odometry_suspect())
    step.evidence.matching_rate_at_prediction = matching_rate(matcher.field(), points, tracker.predicted().pose);
  add_likelihood_match(matcher, tracker, scan, points, fusion, step.evidence);
  return step;
}

Estimate estimate_of(const Tracker& tracker, const EnvironmentMeasure& env, double score) {
  Estimate e;
  e.pose = tracker.belief().pose;
  e.long_straight = env.long_straight;
  e.env_measure = env.env_measure;
  e.env_distance_m = env.env_distance_m;
  e.score = score;
  e.state = tracker.state();
  e.odometry_suspect = tracker.odometry_suspect();
  return e;
}

// A matching variant: its Tracker, and the recovery by whole-map search while lost (tracking.h).
// update() records the scan for recovery, lets it re-initialise the tracker on a found verdict,
// and then runs the variant's own step; a variant started without a pose (reset_unknown) makes
// no local match until the first fix.
class TrackingLocalizer : public Localizer {
 public:
  TrackingLocalizer(const LocalizerConfig& config, const GlobalLocalizer* global)
      : config_(config),
        tracker_(config.gate, config.fusion.odometry, config.odometry_check),
        recovery_(global, config.recovery) {}
  void reset(const Pose2& T_map_base, const Pose2& odom) override {
    tracker_.reset(T_map_base, odom, initial_covariance(config_.fusion));
    recovery_.clear();
    on_reset();
  }
  void reset_unknown(const Pose2& odom) override {
    tracker_.reset_unknown(odom);
    recovery_.clear();
    on_reset();
  }
  Estimate update(const LaserScan& scan, const Pose2& odom) final {
    const bool fixed = recovery_.step(scan, odom, tracker_);
    Estimate e;
    if (tracker_.unknown()) {
      tracker_.predict(odom, scan.stamp_s);
      tracker_.reject();
      EnvironmentMeasure not_judged;
      not_judged.long_straight = false;
      e = estimate_of(tracker_, not_judged, 0.0);
    } else {
      e = step(scan, odom);
    }
    e.relocalized = fixed;
    e.ambiguous = recovery_.ambiguous();
    return e;
  }

 protected:
  virtual Estimate step(const LaserScan& scan, const Pose2& odom) = 0;
  virtual void on_reset() {}

  LocalizerConfig config_;
  Tracker tracker_;
  Recovery recovery_;
};

// The paper's baseline: CSM tracking (Algorithm 1) from the odometry prediction, with no regard
// to the environment; the prior, gate and lost/found rule of tracking.h.
class CsmLocalizer final : public TrackingLocalizer {
 public:
  CsmLocalizer(const LikelihoodField& field, const LocalizerConfig& config, const GlobalLocalizer* global)
      : TrackingLocalizer(config, global), matcher_(field, config.csm) {}
  const std::string& name() const override { return name_; }

 private:
  Estimate step(const LaserScan& scan, const Pose2& odom) override {
    tracker_.predict(odom, scan.stamp_s);
    const CsmStep csm = csm_step(matcher_, tracker_, scan, config_.fusion);
    if (tracker_.gate(csm.evidence).accepted)
      tracker_.accept_map(csm.result.pose, csm.evidence.covariance);
    else
      tracker_.reject();
    EnvironmentMeasure not_judged;  // csm does not judge the scene
    not_judged.long_straight = false;
    return estimate_of(tracker_, not_judged, csm.result.score);
  }

  std::string name_ = "csm";
  CorrelativeScanMatcher matcher_;
};

// The paper's method (Algorithms 1-3). Algorithm 3 runs CSM in both branches (eq 10 needs the CSM
// pose), so the order is: predict, CSM, gate, judge the scene, choose or fuse.
class CsmLineFitLocalizer final : public TrackingLocalizer {
 public:
  CsmLineFitLocalizer(const LikelihoodField& field, const LocalizerConfig& config, const GlobalLocalizer* global)
      : TrackingLocalizer(config, global), matcher_(field, config.csm) {}
  const std::string& name() const override { return name_; }

 private:
  Estimate step(const LaserScan& scan, const Pose2& odom) override {
    const Pose2 predicted = tracker_.predict(odom, scan.stamp_s).pose;
    const CsmStep csm = csm_step(matcher_, tracker_, scan, config_.fusion);  // Algorithm 1
    const EnvironmentMeasure env =                                           // Algorithm 3 lines 2-3
        evaluate_scene_weighted(scan, config_.segmentation, config_.linefit, config_.environment);
    if (tracker_.gate(csm.evidence).accepted) {
      // While lost the prediction is known to be off: a candidate is the match itself, not eq 10's
      // blend; while the odometry is suspect, eq 10's (X, Y, θ)_inter is the suspect one: the match.
      const Pose2 pose = env.long_straight && !tracker_.lost() && !tracker_.odometry_suspect()
                             ? fuse_eq10(csm.result.pose, predicted, config_.fusion.p)  // eq 10
                             : csm.result.pose;
      tracker_.accept_map(pose, csm.evidence.covariance);
    } else {
      tracker_.reject();
    }
    return estimate_of(tracker_, env, csm.result.score);
  }

  std::string name_ = "csm_linefit";
  CorrelativeScanMatcher matcher_;
};

// Table 5's comparison: ICP in place of CSM, RANSAC in place of the weighted fit, same rule. The
// RANSAC generator is seeded per scan from (ransac.seed, scan index), so a scan's lines do not
// depend on what came before. Score: the ICP inlier rate. ICP cannot search, so while lost or
// with the odometry suspect it takes a CSM search of the tracker's window (the only CSM it runs)
// and the gate reads that match.
class IcpRansacLocalizer final : public TrackingLocalizer {
 public:
  IcpRansacLocalizer(const LikelihoodField& field, const LocalizerConfig& config, const GlobalLocalizer* global)
      : TrackingLocalizer(config, global), field_(field), icp_(field, config.icp), wide_csm_(field, config.csm) {}
  const std::string& name() const override { return name_; }

 private:
  void on_reset() override { scan_index_ = 0; }
  Estimate step(const LaserScan& scan, const Pose2& odom) override {
    const Pose2 predicted = tracker_.predict(odom, scan.stamp_s).pose;
    MatchEvidence evidence;
    // Lost, or with the odometry suspect, ICP's start (the prediction) is in doubt and ICP cannot
    // search: the CSM search of the tracker's window makes the match instead.
    const bool search = tracker_.lost() || tracker_.odometry_suspect();
    if (search) evidence = csm_step(wide_csm_, tracker_, scan, config_.fusion).evidence;
    const IcpResult icp = search ? IcpResult{} : icp_.match(scan, predicted, &tracker_.predicted().covariance);
    if (!search) {
      const std::vector<Eigen::Vector2d> points = scan_points_in_base(scan);
      evidence = {icp.ok, icp.pose, icp.inlier_rate, matching_rate(field_, points, icp.pose), icp.covariance, false};
      evidence.endpoints = int(points.size());
      // The fit check compares matches of one objective: CSM's MAP match and CSM's match of the
      // likelihood alone (ICP's pose minimises another cost, and fits a little worse by the rate).
      if (tracker_.wants_likelihood_match(evidence)) {
        const MatchEvidence csm = csm_step(wide_csm_, tracker_, scan, config_.fusion).evidence;
        evidence.likelihood = csm.likelihood;
        evidence.map_matching_rate = csm.matching_rate;
      }
    }
    std::seed_seq seq{config_.ransac.seed, scan_index_++};
    std::mt19937 rng(seq);
    const EnvironmentMeasure env = evaluate_scene_ransac(scan, config_.ransac, config_.environment, rng);
    if (tracker_.gate(evidence).accepted) {
      // Lost or suspect, the gate read the CSM match of the tracker's window, so that is the pose:
      // a lost variant's candidate, and not eq 10's blend with a suspect prediction.
      const Pose2 pose = search              ? evidence.pose
                         : env.long_straight ? fuse_eq10(icp.pose, predicted, config_.fusion.p)
                                             : icp.pose;
      tracker_.accept_map(pose, evidence.covariance);
    } else {
      tracker_.reject();
    }
    return estimate_of(tracker_, env, icp.inlier_rate);
  }

  std::string name_ = "icp_ransac";
  const LikelihoodField& field_;
  IcpMatcher icp_;
  CorrelativeScanMatcher wide_csm_;  // the lost state's wide search
  std::uint32_t scan_index_ = 0;
};

// Ours: every scan, a Kalman update of the odometry prediction by the CSM pose with the CSM
// covariance (pose_fusion.h). No threshold and no p: the gain is large across a corridor and
// small along a bare one, and changes smoothly as features come into view. The prediction's
// covariance is also the CSM search's prior (eq 2).
class CsmInfoLocalizer final : public TrackingLocalizer {
 public:
  CsmInfoLocalizer(const LikelihoodField& field, const LocalizerConfig& config, const GlobalLocalizer* global)
      : TrackingLocalizer(config, global), matcher_(field, config.csm) {}
  const std::string& name() const override { return name_; }

 private:
  Estimate step(const LaserScan& scan, const Pose2& odom) override {
    const GaussianPose predicted = tracker_.predict(odom, scan.stamp_s);
    // The prior picks the peak (eq 2); inside its cell the measurement is the likelihood's alone,
    // since the Kalman update below brings the prediction in (it must not count twice).
    const CsmStep csm = csm_step(matcher_, tracker_, scan, config_.fusion, false);
    if (tracker_.gate(csm.evidence).accepted) {
      // While lost the prediction is no prior worth fusing with: a candidate is the match itself.
      // While the odometry is suspect, the match (its peak picked under the widened prior) is the
      // pose, as for csm: along a corridor R is wide, and a Kalman update would keep the lie.
      if (tracker_.lost())
        tracker_.accept({csm.result.pose, csm.evidence.covariance});
      else if (tracker_.odometry_suspect() || tracker_.fits_elsewhere())
        tracker_.accept_map(csm.result.pose, csm.evidence.covariance);
      else
        tracker_.accept(fuse_information(predicted, csm.result.pose, csm.evidence.covariance).fused);
    } else {
      tracker_.reject();
    }
    const EnvironmentMeasure env =
        evaluate_scene_weighted(scan, config_.segmentation, config_.linefit, config_.environment);
    return estimate_of(tracker_, env, csm.result.score);
  }

  std::string name_ = "csm_info";
  CorrelativeScanMatcher matcher_;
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
                                          const LikelihoodField& field, const GlobalLocalizer* global) {
  if (name == "odometry") return std::make_unique<OdometryLocalizer>();
  if (name == "csm") return std::make_unique<CsmLocalizer>(field, config, global);
  if (name == "csm_linefit") return std::make_unique<CsmLineFitLocalizer>(field, config, global);
  // Table 5's comparison keeps its own recovery only (a wide CSM search around the prediction):
  // the paper's ICP + RANSAC has no global search, and with one it did worse on ACES: relocalized
  // early, ICP slid along the same corridor again (docs/measured-notes.md).
  if (name == "icp_ransac") return std::make_unique<IcpRansacLocalizer>(field, config, nullptr);
  if (name == "csm_info") return std::make_unique<CsmInfoLocalizer>(field, config, global);
  throw std::invalid_argument("unknown localizer variant '" + name + "'");
}

}  // namespace hallway::localizer
