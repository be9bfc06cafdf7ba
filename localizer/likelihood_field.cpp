#include "localizer/likelihood_field.h"

#include <cmath>
#include <limits>

#include "localizer/distance_transform.h"

namespace hallway::localizer {

LikelihoodField make_likelihood_field(const OccupancyGrid& grid, const LikelihoodFieldConfig& config) {
  LikelihoodField field;
  field.width = grid.width;
  field.height = grid.height;
  field.resolution_m = grid.resolution_m;
  field.origin_m = grid.origin_m;
  if (grid.empty()) return field;
  // The distance is measured to the surface cells: occupied cells with a non-occupied
  // 4-neighbour. Inside a thick obstacle the likelihood falls off again, so a scan pushed into a
  // wall scores less than one lying on its face (filled obstacles would otherwise be a plateau of
  // likelihood 1 that pulls endpoints behind the surfaces).
  std::vector<std::uint8_t> surface(std::size_t(grid.width) * grid.height, 0);
  auto occupied = [&](int ix, int iy) { return !grid.inside(ix, iy) || grid.at(ix, iy) == kOccupied; };
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      surface[std::size_t(iy) * grid.width + ix] =
          grid.at(ix, iy) == kOccupied &&
          !(occupied(ix - 1, iy) && occupied(ix + 1, iy) && occupied(ix, iy - 1) && occupied(ix, iy + 1));
    }
  }
  const std::vector<float> dist = euclidean_distance_transform(surface, grid.width, grid.height);
  const std::size_t n = std::size_t(grid.width) * grid.height;
  field.distance_m.resize(n);
  field.likelihood.resize(n);
  field.refinement.resize(n);
  const double inv_two_sigma2 = 1.0 / (2.0 * config.sigma_m * config.sigma_m);
  const double sharp_m = config.refinement_sigma_m > 0.0 ? config.refinement_sigma_m : grid.resolution_m;
  const double inv_two_sharp2 = 1.0 / (2.0 * sharp_m * sharp_m);
  const bool any_occupied = grid.occupied_count() > 0;
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const std::size_t i = std::size_t(iy) * grid.width + ix;
      const double d = any_occupied ? dist[i] * grid.resolution_m : std::numeric_limits<double>::infinity();
      field.distance_m[i] = float(d);
      field.likelihood[i] = float(std::exp(-d * d * inv_two_sigma2));
      field.refinement[i] = float(std::exp(-d * d * inv_two_sharp2));
    }
  }
  return field;
}

double matching_rate(const LikelihoodField& field, const LaserScan& scan, const Pose2& T_map_base) {
  return matching_rate(field, scan_points_in_base(scan), T_map_base);
}

double matching_rate(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points_base,
                     const Pose2& T_map_base) {
  std::size_t total = 0, matched = 0;
  const double tolerance = field.resolution_m * (1.0 + 1e-6);
  for (const auto& p : points_base) {
    const Eigen::Vector2d q = T_map_base.transform(p);
    const int ix = int(std::floor((q.x() - field.origin_m.x()) / field.resolution_m));
    const int iy = int(std::floor((q.y() - field.origin_m.y()) / field.resolution_m));
    ++total;
    if (field.inside(ix, iy) && field.distance_at(ix, iy) <= tolerance) ++matched;
  }
  return total == 0 ? 0.0 : double(matched) / double(total);
}

}  // namespace hallway::localizer
