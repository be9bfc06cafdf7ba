#include "localizer/pose_refinement.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace hallway::localizer {

double interpolated_likelihood(const LikelihoodField& field, const Eigen::Vector2d& q_map, Eigen::Vector2d* gradient) {
  // Cell ix covers [origin + ix·res, origin + (ix + 1)·res); its value sits at the centre.
  const double u = (q_map.x() - field.origin_m.x()) / field.resolution_m - 0.5;
  const double v = (q_map.y() - field.origin_m.y()) / field.resolution_m - 0.5;
  if (gradient) gradient->setZero();
  if (!(u >= 0.0 && v >= 0.0 && u < field.width - 1 && v < field.height - 1)) return 0.0;
  const int ix = int(u), iy = int(v);
  const double fx = u - ix, fy = v - iy;
  const double f00 = field.refinement_at(ix, iy), f10 = field.refinement_at(ix + 1, iy);
  const double f01 = field.refinement_at(ix, iy + 1), f11 = field.refinement_at(ix + 1, iy + 1);
  if (gradient) {
    gradient->x() = ((1.0 - fy) * (f10 - f00) + fy * (f11 - f01)) / field.resolution_m;
    gradient->y() = ((1.0 - fx) * (f01 - f00) + fx * (f11 - f10)) / field.resolution_m;
  }
  return (1.0 - fy) * ((1.0 - fx) * f00 + fx * f10) + fy * ((1.0 - fx) * f01 + fx * f11);
}

namespace {

Eigen::Vector3d delta(const Pose2& a, const Pose2& b) { return {a.x - b.x, a.y - b.y, wrap_angle(a.theta - b.theta)}; }

// The search's objective on the interpolated field: mean likelihood − ½ · prior penalty.
double objective(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points, const Pose2& x,
                 const RefinementProblem& p) {
  double sum = 0.0;
  for (const auto& q : points) sum += interpolated_likelihood(field, x.transform(q), nullptr);
  const Eigen::Vector3d d = delta(x, p.predicted);
  return sum / double(points.size()) - 0.5 * std::min(d.dot(p.prior_information * d), p.prior_cap);
}

// One Gauss-Newton step of the residuals 1 − f at x (and the prior's, inside the cap).
Eigen::Vector3d gauss_newton_step(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points_base,
                                  const Pose2& x, const Eigen::Matrix3d& prior_gn, const RefinementProblem& problem) {
  const double inv_n = 1.0 / double(points_base.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  const double c = std::cos(x.theta), s = std::sin(x.theta);
  for (const auto& q : points_base) {
    Eigen::Vector2d grad;
    const double f = interpolated_likelihood(field, x.transform(q), &grad);
    // r = 1 − f; ∂r/∂(x, y, θ) = −∇f · ∂q/∂(x, y, θ).
    const Eigen::Vector3d J(-grad.x(), -grad.y(),
                            -(grad.x() * (-s * q.x() - c * q.y()) + grad.y() * (c * q.x() - s * q.y())));
    H += inv_n * J * J.transpose();
    g += inv_n * J * (1.0 - f);
  }
  const Eigen::Vector3d d = delta(x, problem.predicted);
  if (d.dot(problem.prior_information * d) < problem.prior_cap) {  // beyond the cap the prior is flat
    H += prior_gn;
    g += prior_gn * d;
  }
  H.diagonal() += Eigen::Vector3d::Constant(1e-9);  // a flat field leaves H singular
  return -H.ldlt().solve(g);
}

// x moved by step, held within the reach around the lattice pose.
Pose2 within_cell(const Pose2& x, const Eigen::Vector3d& step, const RefinementProblem& p) {
  const Pose2& l = p.lattice_pose;
  return {std::clamp(x.x + step.x(), l.x - p.reach_m, l.x + p.reach_m),
          std::clamp(x.y + step.y(), l.y - p.reach_m, l.y + p.reach_m),
          wrap_angle(l.theta + std::clamp(wrap_angle(x.theta + step.z() - l.theta), -p.reach_rad, p.reach_rad))};
}

}  // namespace

RefinementResult refine_pose(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points_base,
                             const RefinementProblem& problem) {
  RefinementResult out;
  out.pose = problem.lattice_pose;
  if (points_base.empty()) return out;
  out.objective_lattice = out.objective = objective(field, points_base, problem.lattice_pose, problem);
  const double inv_n = 1.0 / double(points_base.size());
  // The data term's gradient in E is mean (1 − f)·∇f, the objective's is mean ∇f: near a match the
  // first is about mean(1 − f) times the second. The prior is scaled by that factor, at the lattice
  // pose, so that data and prior keep the balance the search gave them.
  double miss = 0.0;
  for (const auto& q : points_base)
    miss += 1.0 - interpolated_likelihood(field, problem.lattice_pose.transform(q), nullptr);
  const Eigen::Matrix3d prior_gn = (miss * inv_n) * problem.prior_information;
  Pose2 x = problem.lattice_pose;
  for (int it = 0; it < problem.max_iterations; ++it) {
    const Eigen::Vector3d step = gauss_newton_step(field, points_base, x, prior_gn, problem);
    if (!step.allFinite()) break;
    const Pose2 next = within_cell(x, step, problem);
    const bool small = std::abs(next.x - x.x) < 1e-5 && std::abs(next.y - x.y) < 1e-5 &&
                       std::abs(wrap_angle(next.theta - x.theta)) < 1e-6;
    x = next;
    out.iterations = it + 1;
    if (small) break;
  }
  const double j = objective(field, points_base, x, problem);
  if (j >= out.objective_lattice) {
    out.pose = x;
    out.objective = j;
    out.improved = j > out.objective_lattice;
  }
  return out;
}

}  // namespace hallway::localizer
