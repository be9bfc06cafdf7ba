#include "render/legend.h"

#include <algorithm>
#include <cmath>

#include "render/markers.h"

namespace hallway::render {

namespace {

// Three dots at the size drawn in the plot (a 2 px keyframe dot looks like a 2 px dot here too,
// so the reader knows what to look for), at least 2 px so that none reads as nothing. One dot
// enlarged to a third of a font, as before, matched nothing in the plot.
void draw_dots(GlCanvas& canvas, const Box& b, const LegendEntry& e, const Style& style) {
  const double r = std::clamp(e.size_px, 2.0, (b.y1 - b.y0) / 2), mid_y = (b.y0 + b.y1) / 2;
  const double step = std::max(2.5 * r, style.font / 3.0);
  const double cx = (b.x0 + b.x1) / 2;
  for (int i = -1; i <= 1; ++i) {
    canvas.disc({std::clamp(cx + i * step, b.x0 + r, b.x1 - r), mid_y}, r, e.color);
  }
}

void draw_swatch(GlCanvas& canvas, const LegendPlace& p, const Style& style) {
  const Box& b = p.swatch;
  const Vec2 mid{(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2};
  const LegendEntry& e = p.entry;
  switch (e.glyph) {
    case Glyph::kLine:
      canvas.segment({b.x0, mid.y}, {b.x1, mid.y}, e.color, std::max(2.0, e.size_px));
      break;
    case Glyph::kDisc:
      draw_dots(canvas, b, e, style);
      break;
    case Glyph::kScaleBar: {
      const double tick = 0.3 * style.font, w = std::max(2.0, style.font / 7.0);
      canvas.segment({b.x0, mid.y}, {b.x1, mid.y}, e.color, w);
      canvas.segment({b.x0, mid.y - tick}, {b.x0, mid.y + tick}, e.color, w / 2 + 0.5);
      canvas.segment({b.x1, mid.y - tick}, {b.x1, mid.y + tick}, e.color, w / 2 + 0.5);
      break;
    }
    case Glyph::kStart:
      draw_start_marker(canvas, mid, e.color, e.size_px, style);
      break;
    case Glyph::kEnd:
      draw_end_marker(canvas, mid, e.color, e.size_px, style);
      break;
  }
}

}  // namespace

LegendLayout layout_legend(const std::vector<LegendEntry>& entries, int x, int y, int width, const Style& style) {
  LegendLayout legend;
  if (entries.empty()) return legend;
  const int swatch_w = style.px(2.2), inner = style.px(0.5), spacing = style.px(1.5);
  const int row_h = style.line();
  const int label_max = std::max(style.font, width - swatch_w - inner);
  int cx = x, cy = y;
  for (const LegendEntry& e : entries) {
    LegendEntry placed = e;
    placed.label = fit_text(e.label, label_max, style.label());
    const int sw = e.glyph == Glyph::kScaleBar ? int(std::lround(e.size_px)) : swatch_w;
    const int w = sw + inner + measure_text(placed.label, style.label()).w;
    if (cx > x && cx + w > x + width) {
      cx = x;
      cy += row_h;
    }
    const double mid = cy + row_h / 2.0;
    const double half = 0.35 * row_h;
    legend.places.push_back(
        {placed, {double(cx), mid - half, double(cx + sw), mid + half}, {double(cx + sw + inner), mid}});
    cx += w + spacing;
  }
  legend.height = cy + row_h - y;
  return legend;
}

void draw_legend(GlCanvas& canvas, const LegendLayout& legend, const Style& style, std::vector<TextItem>& texts) {
  for (const LegendPlace& p : legend.places) {
    draw_swatch(canvas, p, style);
    add_text(texts, p.entry.label, p.text_anchor, HAlign::kLeft, VAlign::kMiddle, style.label());
  }
}

}  // namespace hallway::render
