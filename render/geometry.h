// Plain 2D geometry in image pixels (column to the right, row down), shared by the figures.
#pragma once

#include <vector>

#include "render/figures.h"

namespace hallway::render {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

// An axis-aligned box in continuous pixel coordinates, x0 <= x1 and y0 <= y1.
struct Box {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

inline Box to_box(const PixelRect& r) { return {double(r.x), double(r.y), double(r.x + r.w), double(r.y + r.h)}; }

Box grown(const Box& b, double margin);
bool contains(const Box& b, Vec2 p);

// Cuts a polyline to the parts inside `box` (Liang-Barsky per segment). Non-finite points break the
// line. Far-away points are cut here, in doubles, so GL's float pipeline only sees pixels near the
// image.
std::vector<std::vector<Vec2>> clip_polyline(const std::vector<Vec2>& points, const Box& box);

}  // namespace hallway::render
