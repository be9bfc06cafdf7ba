// Text drawn with OpenCV's Hershey font onto the final image, after all GL drawing.
// A text's size is its cap height in pixels (font_px); its box runs from the cap top down to the
// descender bottom, so layouts can stack boxes without overlap.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "render/figures.h"
#include "render/geometry.h"

namespace hallway::render {

enum class HAlign { kLeft, kCentre, kRight };
enum class VAlign { kTop, kMiddle, kBottom };  // cap top, cap middle, descender bottom

struct TextStyle {
  int font_px = 16;
  bool bold = false;
  Color color;
};

struct TextItem {
  std::string text;
  Vec2 anchor;
  HAlign h = HAlign::kLeft;
  VAlign v = VAlign::kTop;
  TextStyle style;
  bool vertical = false;  // reads bottom to top; alignment applies to the rotated box
};

struct TextSize {
  int w = 0;
  int h = 0;    // cap height plus descent
  int cap = 0;  // cap height
};

inline void add_text(std::vector<TextItem>& texts, std::string text, Vec2 anchor, HAlign h, VAlign v,
                     const TextStyle& style, bool vertical = false) {
  texts.push_back({std::move(text), anchor, h, v, style, vertical});
}

TextSize measure_text(const std::string& text, const TextStyle& style);
// The text, shortened with "..." if needed to fit max_w pixels.
std::string fit_text(const std::string& text, int max_w, const TextStyle& style);
// Hershey fonts are ASCII only: a few common symbols become words, other bytes '?'.
std::string ascii_text(const std::string& text);
void draw_texts(cv::Mat& bgr, const std::vector<TextItem>& items);

}  // namespace hallway::render
