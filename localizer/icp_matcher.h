// Point-to-line ICP of a scan against the map: the scan matcher of the paper's ICP-based
// comparison (Table 5; the point-to-line metric of Censi, "An ICP variant using a point-to-line
// metric", ICRA 2008, here against the grid map rather than a reference scan).
//
// Scan side, per iteration: every endpoint at the current pose T_map_base finds the nearest
// surface cell c with normal n (the map side, NearestOccupiedLookup below, is precomputed once);
// pairs farther apart than max_correspondence_m are outliers. The point-to-line residual
// e = n · (q − c) is linearised in (x, y, θ) and one Gauss-Newton step solves the 3x3 normal
// equations. Directions the scan does not constrain (a bare corridor's axis) would make the step
// explode on noise, so the system is solved in the eigenbasis of the (rotation scaled by the RMS
// point range) Hessian and directions with eigenvalue below degenerate_ratio times the largest are
// left unchanged. Stops when the step is below both tolerances (converged) or after
// max_iterations.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "laser_scan.h"
#include "likelihood_field.h"
#include "pose2.h"

namespace hallway::localizer {

struct IcpConfig {
  int max_iterations = 30;
  double max_correspondence_m = 0.30;     // endpoints farther from their surface cell are outliers
  double translation_tolerance_m = 1e-4;  // converged when a step moves less than this ...
  double rotation_tolerance_rad = 1e-5;   // ... and turns less than this
  double degenerate_ratio = 1e-3;         // eigenvalues below this times the largest: not updated
  double normal_radius_m = 0.10;          // PCA neighbourhood of a surface cell's normal, m
  double max_flatness = 0.1;              // PCA λ_min/λ_max above this: a corner, no normal
  int min_inliers = 10;                   // fewer correspondences: no update (result not ok)
  // Floors added to IcpResult::covariance (σ² H⁻¹) for the gate's R (tracking.h).
  double measurement_sigma_m = 0.01;
  double measurement_sigma_rad = 0.002;
  // Eq 2 for ICP: with a prior (match's prior_covariance), Gauss-Newton minimises
  // Σ e_i² / σ² + (x − x_pred)ᵀ Σ⁻¹ (x − x_pred), σ the point-to-line residual's σ below.
  double prior_point_sigma_m = 0.05;
};

// The map side, precomputed once: the surface cells of the map (occupied cells with a free
// 4-neighbour), for every grid cell the index of the nearest surface cell (OpenCV's distance
// transform with DIST_LABEL_PIXEL labels, 5x5 mask), and for every surface cell a normal towards
// free space, the least-variance direction (PCA) of the surface cell centres within
// normal_radius_m. Where that neighbourhood is not flat (a corner: λ_min/λ_max above max_flatness)
// the cell gets no normal and its correspondences are point-to-point; PCA normals of corner cells
// are diagonal and, in a corridor, drag the pose along the axis. The map comes from the likelihood
// field, whose zero-distance cells are the occupied ones, so ICP needs no other input than the
// other matchers.
struct NearestOccupiedLookup {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  std::vector<int> nearest;             // per cell: index of the nearest surface cell, −1 if none
  std::vector<Eigen::Vector2f> normal;  // per surface cell: unit, towards free space
  // Per surface cell: where the surface is taken to be, the cell centre moved half a cell along the
  // normal towards free space (a grid-aligned face lies on the free edge of the cells it touches).
  std::vector<Eigen::Vector2f> surface;
  int surface_cells = 0;

  bool empty() const { return surface_cells == 0; }
  Eigen::Vector2d center_of(int index) const {
    return origin_m + resolution_m * Eigen::Vector2d(index % width + 0.5, index / width + 0.5);
  }
  Eigen::Vector2d surface_point(int index) const { return surface[std::size_t(index)].cast<double>(); }
  // Nearest surface cell of a map point, −1 outside the grid or on an empty map.
  int nearest_to(const Eigen::Vector2d& q) const;
};

NearestOccupiedLookup make_nearest_occupied_lookup(const LikelihoodField& field, double normal_radius_m,
                                                   double max_flatness);

struct IcpResult {
  bool ok = false;  // enough correspondences at the final pose
  Pose2 pose;       // T_map_base (the initial pose when not ok)
  int iterations = 0;
  bool converged = false;
  int points = 0;
  int inliers = 0;                // correspondences within max_correspondence_m at the final pose
  double inlier_rate = 0.0;       // inliers / points
  double rmse_m = 0.0;            // RMS point-to-line residual of the inliers
  int degenerate_directions = 0;  // directions left unchanged in the last step
  // σ² H⁻¹ at the final pose from the point residuals alone (σ = prior_point_sigma_m), each
  // eigenvalue capped at 1 m² (rad² for rotation, via the range scale): a degenerate direction
  // reads as unknown, not as infinitely uncertain. Plus the measurement floors.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

class IcpMatcher {
 public:
  // Builds the lookup from the field (the field need not outlive the matcher).
  IcpMatcher(const LikelihoodField& field, const IcpConfig& config);

  // prior_covariance: eq 2's prior around T_map_base_initial (null: none, plain ICP).
  IcpResult match(const LaserScan& scan, const Pose2& T_map_base_initial,
                  const Eigen::Matrix3d* prior_covariance = nullptr) const;

  const NearestOccupiedLookup& lookup() const { return lookup_; }
  const IcpConfig& config() const { return config_; }

 private:
  IcpConfig config_;
  NearestOccupiedLookup lookup_;
};

}  // namespace hallway::localizer
