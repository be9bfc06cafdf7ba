#include "render/text.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <utility>

namespace hallway::render {

namespace {

constexpr int kFace = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kCapPxAtScale1 = 21.0;  // Hershey simplex cap height at fontScale 1

struct FontParams {
  double scale = 1.0;
  int thickness = 1;
  int cap_px = 16;
  int descent_px = 5;
};

FontParams font_params(const TextStyle& style) {
  FontParams f;
  f.cap_px = std::max(1, style.font_px);
  f.scale = f.cap_px / kCapPxAtScale1;
  f.thickness = std::max(1, int(std::lround(f.cap_px / 16.0))) + (style.bold ? 1 : 0);
  f.descent_px = int(std::ceil(0.35 * f.cap_px)) + f.thickness / 2;
  return f;
}

// Top-left corner of a w x h box anchored at the item's anchor; `middle` is the offset of the
// box's visual middle from its top.
cv::Point box_origin(const TextItem& item, int w, int h, double middle) {
  double x = item.anchor.x, y = item.anchor.y;
  if (item.h == HAlign::kCentre) x -= w / 2.0;
  if (item.h == HAlign::kRight) x -= w;
  if (item.v == VAlign::kMiddle) y -= middle;
  if (item.v == VAlign::kBottom) y -= h;
  return {int(std::lround(x)), int(std::lround(y))};
}

void put_line(cv::Mat& img, const std::string& text, cv::Point top_left, const TextStyle& style) {
  const FontParams f = font_params(style);
  const cv::Point baseline(top_left.x, top_left.y + f.cap_px);
  cv::putText(img, text, baseline, kFace, f.scale, cv::Scalar(style.color.b, style.color.g, style.color.r), f.thickness,
              cv::LINE_AA);
}

// Rotates the image region under the text to horizontal, writes, and rotates it back, so the
// vertical text blends with whatever was drawn there.
void put_vertical(cv::Mat& img, const std::string& text, cv::Rect box, const TextStyle& style) {
  const cv::Rect clipped = box & cv::Rect(0, 0, img.cols, img.rows);
  if (clipped.empty() || clipped != box) return;  // never draw half a rotated label
  cv::Mat horizontal;
  cv::rotate(img(box), horizontal, cv::ROTATE_90_CLOCKWISE);
  put_line(horizontal, text, {0, 0}, style);
  cv::Mat back;
  cv::rotate(horizontal, back, cv::ROTATE_90_COUNTERCLOCKWISE);
  back.copyTo(img(box));
}

}  // namespace

std::string ascii_text(const std::string& text) {
  static const std::pair<const char*, const char*> kWords[] = {
      {"\xC2\xB0", "deg"},   {"\xCE\xB8", "theta"}, {"\xC2\xB5", "u"}, {"\xCE\xBC", "u"},
      {"\xE2\x80\x93", "-"}, {"\xE2\x80\x94", "-"}, {"\xC2\xB2", "^2"}};
  std::string out;
  for (size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [from, to] : kWords) {
      const std::string f(from);
      if (text.compare(i, f.size(), f) == 0) {
        out += to;
        i += f.size();
        replaced = true;
        break;
      }
    }
    if (replaced) continue;
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {  // skip the rest of an unknown UTF-8 sequence
      out += '?';
      ++i;
      while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) ++i;
      continue;
    }
    out += (c < 0x20) ? ' ' : char(c);
    ++i;
  }
  return out;
}

TextSize measure_text(const std::string& text, const TextStyle& style) {
  const FontParams f = font_params(style);
  int baseline = 0;
  const cv::Size s = cv::getTextSize(ascii_text(text), kFace, f.scale, f.thickness, &baseline);
  return {s.width, f.cap_px + f.descent_px, f.cap_px};
}

std::string fit_text(const std::string& text, int max_w, const TextStyle& style) {
  if (measure_text(text, style).w <= max_w) return text;
  std::string s = ascii_text(text);
  while (!s.empty() && measure_text(s + "...", style).w > max_w) s.pop_back();
  return s + "...";
}

void draw_texts(cv::Mat& bgr, const std::vector<TextItem>& items) {
  for (const TextItem& item : items) {
    if (item.text.empty()) continue;
    const std::string text = ascii_text(item.text);
    const TextSize s = measure_text(text, item.style);
    if (!item.vertical) {
      put_line(bgr, text, box_origin(item, s.w, s.h, s.cap / 2.0), item.style);
      continue;
    }
    const cv::Point o = box_origin(item, s.h, s.w, s.w / 2.0);
    put_vertical(bgr, text, cv::Rect(o.x, o.y, s.h, s.w), item.style);
  }
}

}  // namespace hallway::render
