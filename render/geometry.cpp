#include "render/geometry.h"

#include <cmath>

namespace hallway::render {

namespace {

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Liang-Barsky: the parameter interval [t0, t1] of a -> b that lies inside the box.
bool clip_segment(Vec2 a, Vec2 b, const Box& box, double& t0, double& t1) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - box.x0, box.x1 - a.x, a.y - box.y0, box.y1 - a.y};
  t0 = 0.0;
  t1 = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      if (t > t1) return false;
      if (t > t0) t0 = t;
    } else {
      if (t < t0) return false;
      if (t < t1) t1 = t;
    }
  }
  return std::isfinite(t0) && std::isfinite(t1);
}

Vec2 lerp(Vec2 a, Vec2 b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; }

// Keeps b - a finite. A point a billion pixels out is garbage data anyway; only its side matters.
Vec2 tamed(Vec2 p) {
  constexpr double kFar = 1e9;
  return {std::fmax(-kFar, std::fmin(kFar, p.x)), std::fmax(-kFar, std::fmin(kFar, p.y))};
}

}  // namespace

Box grown(const Box& b, double margin) { return {b.x0 - margin, b.y0 - margin, b.x1 + margin, b.y1 + margin}; }

bool contains(const Box& b, Vec2 p) { return p.x >= b.x0 && p.x <= b.x1 && p.y >= b.y0 && p.y <= b.y1; }

std::vector<std::vector<Vec2>> clip_polyline(const std::vector<Vec2>& points, const Box& box) {
  std::vector<std::vector<Vec2>> pieces;
  std::vector<Vec2> current;
  auto flush = [&] {
    if (!current.empty()) pieces.push_back(std::move(current));
    current.clear();
  };
  if (points.size() == 1 && finite(points[0]) && contains(box, points[0])) return {{points[0]}};
  for (size_t i = 1; i < points.size(); ++i) {
    const Vec2 a = tamed(points[i - 1]), b = tamed(points[i]);
    double t0 = 0.0, t1 = 1.0;
    if (!finite(points[i - 1]) || !finite(points[i]) || !clip_segment(a, b, box, t0, t1)) {
      flush();
      continue;
    }
    if (t0 > 0.0) flush();  // the line re-enters the box: start a new piece
    if (current.empty()) current.push_back(lerp(a, b, t0));
    current.push_back(lerp(a, b, t1));
    if (t1 < 1.0) flush();
  }
  flush();
  return pieces;
}

}  // namespace hallway::render
