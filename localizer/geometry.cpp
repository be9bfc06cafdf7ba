#include "localizer/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hallway::localizer {
namespace {

void extend(Bounds& b, const Eigen::Vector2d& p) {
  if (b.empty) {
    b.min = b.max = p;
    b.empty = false;
    return;
  }
  b.min = b.min.cwiseMin(p);
  b.max = b.max.cwiseMax(p);
}

// Projects points on an axis and returns [min, max].
template <typename Points>
std::pair<double, double> project(const Points& points, const Eigen::Vector2d& axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : points) {
    const double d = p.dot(axis);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {lo, hi};
}

}  // namespace

Bounds bounds_of(const Geometry& geometry) {
  Bounds b;
  for (const auto& poly : geometry.polygons)
    for (const auto& v : poly.vertices) extend(b, v);
  for (const auto& c : geometry.circles) {
    extend(b, c.center - Eigen::Vector2d::Constant(c.radius_m));
    extend(b, c.center + Eigen::Vector2d::Constant(c.radius_m));
  }
  return b;
}

ConvexPolygon make_box(const Eigen::Vector2d& center, const Eigen::Vector2d& size, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const Eigen::Vector2d h = 0.5 * size;
  ConvexPolygon box;
  for (const auto& corner : {Eigen::Vector2d(-h.x(), -h.y()), Eigen::Vector2d(h.x(), -h.y()),
                             Eigen::Vector2d(h.x(), h.y()), Eigen::Vector2d(-h.x(), h.y())}) {
    box.vertices.push_back(center + Eigen::Vector2d(c * corner.x() - s * corner.y(), s * corner.x() + c * corner.y()));
  }
  return box;
}

bool overlaps_box(const ConvexPolygon& polygon, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  constexpr double kEps = 1e-9;
  const std::vector<Eigen::Vector2d> square{lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  std::vector<Eigen::Vector2d> axes{{1.0, 0.0}, {0.0, 1.0}};
  const auto& v = polygon.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d e = v[(i + 1) % v.size()] - v[i];
    if (e.squaredNorm() > 0.0) axes.emplace_back(-e.y(), e.x());
  }
  for (auto axis : axes) {
    axis.normalize();
    const auto [a0, a1] = project(v, axis);
    const auto [b0, b1] = project(square, axis);
    if (std::min(a1, b1) - std::max(a0, b0) <= kEps) return false;
  }
  return true;
}

bool overlaps_box(const Circle& circle, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const Eigen::Vector2d nearest = circle.center.cwiseMax(lo).cwiseMin(hi);
  return (nearest - circle.center).norm() < circle.radius_m - 1e-9;
}

}  // namespace hallway::localizer
