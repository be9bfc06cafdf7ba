// The unit under test: a localizer variant consumes, scan by scan, the laser scan and the odometry
// pose at that scan, and returns its estimate of T_map_base. Every variant of a run sees the same
// readings; the harness times update() and scores the poses. A variant never knows whether the
// readings come from the simulator or a recorded log.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "laser_scan.h"
#include "pose2.h"
#include "tracking.h"

namespace hallway::localizer {

struct Estimate {
  Pose2 pose;                   // T_map_base
  bool long_straight = false;   // the variant judged the scene "long straight" (Algorithm 3)
  double env_measure = 0.0;     // ℑ of eq 7 where the variant computes it, else 0
  double env_distance_m = 0.0;  // D of eq 9 where the variant computes it, else 0
  double score = 0.0;           // the matcher's score, where there is one
  // Tracking health (tracking.h): tracking, odometry_suspect (tracking with the odometry
  // distrusted), rejected (the match failed the gate and the pose is the prediction) or lost
  // (searching a wide window); dead reckoning is always tracking.
  TrackState state = TrackState::kTracking;
  bool odometry_suspect = false;  // the variant's odometry check distrusts the odometry (tracking.h)
  bool relocalized = false;       // this scan re-initialised the variant from a whole-map fix (tracking.h)
  // This scan's whole-map search answered *ambiguous*: the scan fits places it cannot tell apart
  // (twin corridors), so the variant waits for a longer history (tracking.h, Recovery).
  bool ambiguous = false;
  // The estimate's covariance (x, y, θ; m², m·rad, rad²) where the variant reports one: an external
  // localizer of protocol 2 (harness/run/external_localizer.h). Scored as NEES (metrics.h).
  std::optional<Eigen::Matrix3d> covariance;
};

class Localizer {
 public:
  virtual ~Localizer() = default;
  virtual const std::string& name() const = 0;
  // Starts at a known pose; odom is the odometry pose at that instant.
  virtual void reset(const Pose2& T_map_base, const Pose2& odom) = 0;
  // Starts without a pose (a wake-up): matching variants begin lost and wait for a whole-map fix;
  // dead reckoning starts at the map origin.
  virtual void reset_unknown(const Pose2& odom) { reset(Pose2{}, odom); }
  virtual Estimate update(const LaserScan& scan, const Pose2& odom) = 0;
};

// Tracks the odometry increment since the last update: the prediction every variant starts from,
// last estimate ⊕ (odom_prev⁻¹ ⊕ odom).
class OdometryPredictor {
 public:
  void reset(const Pose2& T_map_base, const Pose2& odom) {
    last_ = T_map_base;
    odom_ = odom;
  }
  Pose2 predict(const Pose2& odom) const { return last_ * between(odom_, odom); }
  void commit(const Pose2& T_map_base, const Pose2& odom) { reset(T_map_base, odom); }
  const Pose2& last() const { return last_; }

 private:
  Pose2 last_;
  Pose2 odom_;
};

}  // namespace hallway::localizer
