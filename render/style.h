// Sizes and colours shared by every figure, all derived from the font size so that a larger font
// scales the whole layout rather than crowding it.
#pragma once

#include <algorithm>
#include <cmath>

#include "render/figures.h"
#include "render/text.h"

namespace hallway::render {

constexpr int kMinFontPx = 12;
constexpr int kMaxFontPx = 64;
// Rendering at twice the size and averaging down gives clean lines; very large figures render at
// 1x instead, to keep the canvas (width x height x 4 bytes x factor^2) below about 128 MB.
inline int supersample_for(int width_px, int height_px) { return double(width_px) * double(height_px) <= 8e6 ? 2 : 1; }

struct Style {
  explicit Style(const FigureOptions& opt)
      : font(std::clamp(opt.font_px, kMinFontPx, kMaxFontPx)), background(opt.background), text_color(opt.text) {}

  int font;
  Color background;
  Color text_color;
  Color axis{60, 60, 60};
  Color grid{228, 228, 228};
  Color marker_outline{20, 20, 20};
  Color neutral{110, 110, 110};  // legend glyphs that stand for every line (start, end)

  int px(double font_multiple) const { return int(std::lround(font_multiple * font)); }
  int pad() const { return px(0.75); }
  int gap() const { return px(0.4); }
  int tick() const { return px(0.4); }
  int line() const { return px(1.6); }  // height of one row of text
  int title_font() const { return px(1.25); }
  int title_line() const { return int(std::lround(1.7 * title_font())); }
  double axis_width() const { return std::max(1.0, font / 14.0); }

  TextStyle label() const { return {font, false, text_color}; }
  TextStyle title() const { return {title_font(), true, text_color}; }
};

}  // namespace hallway::render
