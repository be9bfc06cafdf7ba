// Start and end markers of a trajectory: a disc and a square, each in the line's colour with a
// dark rim so that they stay visible on the line and on dark map cells.
#pragma once

#include "render/gl_canvas.h"
#include "render/style.h"

namespace hallway::render {

double marker_radius_px(double line_width_px, const Style& style);
void draw_start_marker(GlCanvas& canvas, Vec2 p, Color c, double radius_px, const Style& style);
void draw_end_marker(GlCanvas& canvas, Vec2 p, Color c, double radius_px, const Style& style);

}  // namespace hallway::render
