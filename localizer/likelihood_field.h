// The Gaussian smear of Algorithm 1, line 3: every cell scores exp(-d²/2σ²), d the distance from
// the cell centre to the nearest surface cell centre (an occupied cell next to a non-occupied one). The distance is
// the exact Euclidean distance transform of distance_transform.h (OpenCV's breaks beyond ~33,000 cells on a side); the
// raw distance is kept too (matching rate, ICP data association).
// A second, sharper smear serves the continuous refinement (pose_refinement.h): the search needs a
// smear of about two cells, so that its lattice and its bounds see a surface from the neighbouring
// cells, but interpolated between cell centres that smear is nearly flat within a cell, and a short
// scan's heading is then placed by the smear, not by the walls. With σ of one cell the refinement
// sees the surface within the cell (the keyframe protocol's figures: docs/benchmarks.md).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "laser_scan.h"
#include "occupancy_grid.h"
#include "pose2.h"

namespace hallway::localizer {

struct LikelihoodFieldConfig {
  double sigma_m = 0.10;  // σ of the Gaussian smear; about two cells of a 0.05 m map
  // σ of the refinement's smear; 0: one cell of the map (its resolution).
  double refinement_sigma_m = 0.0;
};

struct LikelihoodField {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  std::vector<float> likelihood;  // row-major like OccupancyGrid, in [0, 1]
  std::vector<float> distance_m;  // distance to the nearest surface cell
  std::vector<float> refinement;  // the same smear with LikelihoodFieldConfig::refinement_sigma_m

  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  float likelihood_at(int ix, int iy) const { return likelihood[std::size_t(iy) * width + ix]; }
  float distance_at(int ix, int iy) const { return distance_m[std::size_t(iy) * width + ix]; }
  float refinement_at(int ix, int iy) const { return refinement[std::size_t(iy) * width + ix]; }
};

LikelihoodField make_likelihood_field(const OccupancyGrid& grid, const LikelihoodFieldConfig& config);

// Fraction of the scan's valid endpoints, placed at T_map_base, whose cell is within one cell
// (resolution) of an occupied cell. The design's per-scan "matching rate"; 0 for an empty scan.
double matching_rate(const LikelihoodField& field, const LaserScan& scan, const Pose2& T_map_base);
// The same for endpoints given in the base frame.
double matching_rate(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points_base,
                     const Pose2& T_map_base);

}  // namespace hallway::localizer
