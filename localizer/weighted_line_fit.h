// Weighted line fitting (the paper's Algorithm 2; Pfister, Roumeliotis, Burdick, "Weighted line
// fitting algorithms for mobile robot map building and efficient data representation", ICRA 2003).
//
// A line in normal form: x cos α + y sin α = r (r ≥ 0, α the direction of the normal). Each point
// comes from eq 6, u_i = (ρ_i + ε_ρ)[cos(β_i + ε_β), sin(β_i + ε_β)], so to first order its
// covariance is Q_i = J_i diag(σ_ρ², σ_β²) J_iᵀ with J_i = [u_i/ρ_i, ρ_i ∂u/∂β]. Only the part of Q_i
// along the line normal n = (cos α, sin α) moves the point off the line:
//     σ_i² = nᵀ Q_i n = σ_ρ² cos²(α − β_i) + ρ_i² σ_β² sin²(α − β_i),
// and the maximum-likelihood line minimises Σ w_i (x_i cos α + y_i sin α − r)² with w_i = 1/σ_i².
// For fixed weights the minimiser is closed-form (weighted centroid and weighted scatter S):
//     α = ½ atan2(−2 S_xy, S_yy − S_xx),   r = x̄ cos α + ȳ sin α;
// the weights depend on α (the incidence angle), so fit and weights are iterated from the
// unweighted (total least squares) fit until α moves less than tolerance_rad.
//
// Covariance of (α, r): the inverse of the Fisher information of the weighted residuals, F = Σ w_i
// g_i g_iᵀ with g_i = ∂(x_i cos α + y_i sin α − r)/∂(α, r) = (t_i, −1), t_i the point's coordinate
// along the line direction. This is the first-order covariance of Pfister et al.'s closed form.
// We read Algorithm 2's "initial random estimation" as this deterministic start (segmentation
// already grouped the points; ransac_line_fit.h is the random alternative).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "pose2.h"
#include "scan_segmentation.h"

namespace hallway::localizer {

struct LineFitConfig {
  double range_sigma_m = 0.012;                 // σ of ε_ρ (eq 6); LMS111 statistical error, m
  double bearing_sigma_rad = deg_to_rad(0.01);  // σ of ε_β (eq 6)
  int max_iterations = 10;                      // re-weighting rounds
  double tolerance_rad = 1e-7;                  // stop when α changes less
};

// A fitted line segment, in the frame of its points.
struct LineSegment {
  double alpha_rad = 0.0;                                // normal direction, (−π, π]
  double r_m = 0.0;                                      // distance of the line from the origin, ≥ 0
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // of (α, r): rad², rad·m, m²
  Eigen::Vector2d start = Eigen::Vector2d::Zero();       // first point projected on the line
  Eigen::Vector2d end = Eigen::Vector2d::Zero();         // last point projected on the line
  int first_beam = 0;
  int last_beam = 0;
  int points = 0;
  double rms_residual_m = 0.0;  // unweighted RMS distance of the points from the line
  int iterations = 0;
  bool converged = false;

  double length_m() const { return (end - start).norm(); }
  Eigen::Vector2d normal() const { return {std::cos(alpha_rad), std::sin(alpha_rad)}; }
  Eigen::Vector2d direction() const { return {-std::sin(alpha_rad), std::cos(alpha_rad)}; }
  // Signed distance of p from the line (positive on the side away from the origin).
  double distance(const Eigen::Vector2d& p) const { return normal().dot(p) - r_m; }
};

// σ_i² of the point projected on the normal of a line with normal direction alpha_rad.
double normal_variance(const ScanPoint& point, double alpha_rad, const LineFitConfig& config);

// Fits the points [segment.first, segment.last]; at least two distinct points.
LineSegment fit_weighted_line(const std::vector<ScanPoint>& points, const Segment& segment,
                              const LineFitConfig& config);

// Every segment of a segmentation, in beam order.
std::vector<LineSegment> fit_weighted_lines(const std::vector<ScanPoint>& points, const std::vector<Segment>& segments,
                                            const LineFitConfig& config);

// Normal form of the best line through points with weights (closed form, fixed weights): fills
// alpha_rad and r_m. Shared with the RANSAC refit. Weights must be positive.
void fit_normal_form(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& weights, double& alpha_rad,
                     double& r_m);

// Completes a line from its normal form and points: end points, extent, residual; covariance with
// the given weights (empty weights: unit weights scaled by the residual variance).
void finish_line(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& weights, LineSegment& line);

}  // namespace hallway::localizer
