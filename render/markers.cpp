#include "render/markers.h"

#include <algorithm>

namespace hallway::render {

namespace {

double rim_px(double radius_px) { return std::max(1.0, 0.25 * radius_px); }

}  // namespace

double marker_radius_px(double line_width_px, const Style& style) {
  return std::max({0.35 * style.font, 2.0 * line_width_px, 3.0});
}

void draw_start_marker(GlCanvas& canvas, Vec2 p, Color c, double radius_px, const Style& style) {
  canvas.disc(p, radius_px + rim_px(radius_px), style.marker_outline);
  canvas.disc(p, radius_px, c);
}

void draw_end_marker(GlCanvas& canvas, Vec2 p, Color c, double radius_px, const Style& style) {
  const double r = 0.9 * radius_px, o = r + rim_px(radius_px);
  canvas.fill_rect({p.x - o, p.y - o, p.x + o, p.y + o}, style.marker_outline);
  canvas.fill_rect({p.x - r, p.y - r, p.x + r, p.y + r}, c);
}

}  // namespace hallway::render
