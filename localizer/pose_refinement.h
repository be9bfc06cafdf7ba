// Sub-cell poses. The correlative search answers on a lattice: translations in whole cells from the
// prediction, rotations in whole steps. The lattice winner is refined continuously, as Cartographer
// refines its correlative answer with Ceres: Gauss-Newton on
//   E(x) = ½ (1/n) Σ_i (1 − f(T(x) p_i))² + ½ c (w / β) (x − x_pred)ᵀ Λ (x − x_pred),
// f the field's refinement smear (likelihood_field.h: σ of one cell, sharper than the search's)
// interpolated bilinearly between cell centres, Λ the block-diagonal
// information of the motion prior (eq 2, as in the search; w = prior_weight, β =
// score_to_log_likelihood) or zero without a prior, and c = mean(1 − f) at the lattice pose: E's
// data gradient is about c times that of the search's objective (mean f − prior), so c keeps the
// prior's weight against the data as in the search. Each step is clamped to a reach around the
// lattice pose (CsmConfig: ± one cell and ± 1.5 rotation steps): the search has decided where the
// answer is to within its lattice, but its smear is two cells wide and rounds endpoints to cells,
// so the sharper field's optimum can lie in the neighbouring cell or step (the reach was chosen on
// Intel's keyframe protocol against the winner's own cell and step: docs/benchmarks.md).
// The refined pose is kept only when it does not lower the refinement's objective (mean bilinear
// likelihood of the sharp field minus the prior penalty) against the lattice pose, so refinement
// never makes a match worse by the measure it optimises.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "likelihood_field.h"
#include "pose2.h"

namespace hallway::localizer {

struct RefinementProblem {
  Pose2 lattice_pose;  // the search's winner, T_map_base
  Pose2 predicted;     // the prior's mean
  // (w / β) · Σ⁻¹ of the prior, block-diagonal; zero: no prior.
  Eigen::Matrix3d prior_information = Eigen::Matrix3d::Zero();
  // The robust prior's cap (CsmConfig::prior_cap_sigma) on (x − x_pred)ᵀ Λ (x − x_pred): beyond it
  // the prior is flat, adds nothing to E's gradient and a constant to the objective.
  double prior_cap = 1e300;
  double reach_m = 0.05;      // translation bound around lattice_pose, per axis
  double reach_rad = 0.0015;  // rotation bound around lattice_pose
  int max_iterations = 8;
};

struct RefinementResult {
  Pose2 pose;  // refined (or lattice_pose when refinement did not help)
  bool improved = false;
  int iterations = 0;
  double objective_lattice = 0.0;  // mean bilinear refinement smear − prior penalty, at lattice_pose
  double objective = 0.0;          // ... at pose
};

// The refinement smear at a map point, bilinear between cell centres, and its gradient (per
// metre); 0 outside the grid.
double interpolated_likelihood(const LikelihoodField& field, const Eigen::Vector2d& q_map, Eigen::Vector2d* gradient);

RefinementResult refine_pose(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points_base,
                             const RefinementProblem& problem);

}  // namespace hallway::localizer
