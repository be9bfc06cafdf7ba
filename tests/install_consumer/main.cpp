// Matches a corner seen from 0.2 m off against the map of that corner with the installed matcher.
#include <hallway/localizer/correlative_scan_matcher.h>
#include <hallway/localizer/occupancy_grid.h>

#include <cmath>
#include <cstdio>

int main() {
  namespace loc = hallway::localizer;
  loc::OccupancyGrid grid = loc::make_grid({-1.0, -1.0}, {3.0, 3.0}, 0.05, 0.5);
  std::vector<Eigen::Vector2d> points;  // the corner's walls x = 2 and y = 2, seen from the origin
  for (double t = 0.0; t < 2.0; t += 0.05) {
    grid.at(grid.cell_of({2.0, t}).x(), grid.cell_of({2.0, t}).y()) = loc::kOccupied;
    grid.at(grid.cell_of({t, 2.0}).x(), grid.cell_of({t, 2.0}).y()) = loc::kOccupied;
    points.push_back({2.0 - 0.2, t}), points.push_back({t - 0.2, 2.0});
  }
  const loc::LikelihoodField field = loc::make_likelihood_field(grid, {});
  const loc::CorrelativeScanMatcher csm(field, {});
  const loc::CsmResult r = csm.match_points(points, {0.0, 0.0, 0.0});
  std::printf("matched (%.3f, %.3f, %.4f) score %.3f\n", r.pose.x, r.pose.y, r.pose.theta, r.score);
  return r.ok && std::abs(r.pose.x - 0.2) < 0.05 && std::abs(r.pose.y) < 0.05 && std::abs(r.pose.theta) < 0.02 ? 0 : 1;
}
