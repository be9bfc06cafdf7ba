// Bounding boxes in data units (metres, or plot values), grown only by finite points within
// 1e9 units of the origin.
#pragma once

#include <array>
#include <limits>
#include <vector>

namespace hallway::render {

struct Extent {
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = std::numeric_limits<double>::infinity();
  double x1 = -std::numeric_limits<double>::infinity();
  double y1 = -std::numeric_limits<double>::infinity();

  bool valid() const { return x0 <= x1 && y0 <= y1; }
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  void add(double x, double y);
  void add(const Extent& e);
  void add(const std::vector<std::array<double, 2>>& points);
};

// e limited to `limit` (both valid).
Extent clamped(const Extent& e, const Extent& limit);
// e grown by `fraction` of its larger span on every side, and to at least min_span on each axis.
Extent padded(const Extent& e, double fraction, double min_span);

}  // namespace hallway::render
