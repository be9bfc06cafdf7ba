#include "render/extent.h"

#include <algorithm>
#include <cmath>

namespace hallway::render {

void Extent::add(double x, double y) {
  // Beyond a million kilometres a coordinate is corrupt data; it would only squash the view.
  constexpr double kFar = 1e9;
  if (!(std::abs(x) <= kFar) || !(std::abs(y) <= kFar)) return;
  x0 = std::min(x0, x), x1 = std::max(x1, x);
  y0 = std::min(y0, y), y1 = std::max(y1, y);
}

void Extent::add(const Extent& e) {
  if (!e.valid()) return;
  add(e.x0, e.y0);
  add(e.x1, e.y1);
}

void Extent::add(const std::vector<std::array<double, 2>>& points) {
  for (const auto& p : points) add(p[0], p[1]);
}

Extent clamped(const Extent& e, const Extent& limit) {
  Extent c;
  c.x0 = std::clamp(e.x0, limit.x0, limit.x1), c.x1 = std::clamp(e.x1, limit.x0, limit.x1);
  c.y0 = std::clamp(e.y0, limit.y0, limit.y1), c.y1 = std::clamp(e.y1, limit.y0, limit.y1);
  return c;
}

Extent padded(const Extent& e, double fraction, double min_span) {
  Extent p = e;
  const double margin = fraction * std::max(e.width(), e.height());
  p.x0 -= margin, p.x1 += margin, p.y0 -= margin, p.y1 += margin;
  auto widen = [min_span](double& lo, double& hi) {
    const double grow = std::max(0.0, min_span - (hi - lo)) / 2.0;
    lo -= grow, hi += grow;
  };
  widen(p.x0, p.x1);
  widen(p.y0, p.y1);
  return p;
}

}  // namespace hallway::render
