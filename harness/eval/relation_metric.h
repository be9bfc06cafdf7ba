// Trajectory accuracy against references: the relation metric of the SLAM benchmark and the
// absolute pose error of the paper's eqs 11-12.
//
// Relation metric: R. Kümmerle, B. Steder, C. Dornhege, M. Ruhnke, G. Grisetti, C. Stachniss and
// A. Kleiner, "On measuring the accuracy of SLAM algorithms", Autonomous Robots 27(4), 2009, as
// ../shared/datasets/README.md "Benchmark metric" states it. For each relation (i, j, T_ij):
//   δ = p(i)⁻¹ ⊕ p(j)
//   translational error  e_t = |δ.xy − T_ij.xy|                 (metres)
//   rotational error     e_r = |wrap(δ.θ − T_ij.θ)|             (reported in degrees)
// and the mean and standard deviation over all relations of e_t, e_t², e_r, e_r².
// Standard deviations are population standard deviations (divide by N, not N − 1).
#pragma once

#include <cstddef>
#include <vector>

#include "harness/formats/dataset.h"
#include "localizer/pose2.h"

namespace hallway::harness {

struct RelationMetric {
  std::size_t count = 0;
  double translation_mean_m = 0.0;
  double translation_std_m = 0.0;       // population std
  double translation_sq_mean_m2 = 0.0;  // mean of e_t²
  double translation_sq_std_m2 = 0.0;
  double rotation_mean_deg = 0.0;
  double rotation_std_deg = 0.0;
  double rotation_sq_mean_deg2 = 0.0;  // mean of e_r² with e_r in degrees
  double rotation_sq_std_deg2 = 0.0;
  std::vector<double> translation_errors_m;  // per relation, in the order given
  std::vector<double> rotation_errors_deg;
};

// Scores the estimated poses (indexed by scan index; T_world_base in any one fixed frame) on the
// relations. Throws std::invalid_argument if a relation refers to a scan index outside `poses`.
// No relations give count 0 and all figures 0.
RelationMetric relation_metric(const std::vector<localizer::Pose2>& poses, const std::vector<Relation>& relations);

struct ApeResult {
  std::size_t count = 0;
  double rmse_translation_m = 0.0;  // eq 11: sqrt(mean |p.xy − g.xy|²)
  double rmse_rotation_deg = 0.0;   // eq 12: sqrt(mean wrap(p.θ − g.θ)²), wrap to (-180, 180]
  double max_translation_m = 0.0;   // the largest |p.xy − g.xy|: a track that lost the way once shows here
};

// Absolute pose error between two pose lists of equal length, pose i against reference i, in
// the frame both are given in (no alignment). Throws std::invalid_argument on a length mismatch.
ApeResult absolute_pose_error(const std::vector<localizer::Pose2>& estimate,
                              const std::vector<localizer::Pose2>& reference);

}  // namespace hallway::harness
