// A legend that flows its entries left to right in a band of its own, wrapping into rows, so it
// never covers data however elongated the plot is.
#pragma once

#include <string>
#include <vector>

#include "render/gl_canvas.h"
#include "render/style.h"
#include "render/text.h"

namespace hallway::render {

enum class Glyph { kLine, kDisc, kStart, kEnd, kScaleBar };

struct LegendEntry {
  std::string label;
  Color color;
  Glyph glyph = Glyph::kLine;
  double size_px = 2.0;  // line width, disc radius, or the scale bar's length
};

struct LegendPlace {
  LegendEntry entry;
  Box swatch;
  Vec2 text_anchor;  // left, cap middle
};

struct LegendLayout {
  std::vector<LegendPlace> places;
  int height = 0;
};

LegendLayout layout_legend(const std::vector<LegendEntry>& entries, int x, int y, int width, const Style& style);
void draw_legend(GlCanvas& canvas, const LegendLayout& legend, const Style& style, std::vector<TextItem>& texts);

}  // namespace hallway::render
