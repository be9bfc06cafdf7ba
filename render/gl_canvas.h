// An off-screen OSMesa (Mesa llvmpipe) drawing surface in image pixels: column to the right, row
// down, like the final PNG. It renders at `supersample` times the size and averages down
// (cv::INTER_AREA), which together with GL_LINE_SMOOTH gives clean anti-aliased lines.
// Legacy fixed-function GL 1.x only; one context per canvas, current on the calling thread.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "render/figures.h"
#include "render/geometry.h"

struct osmesa_context;  // OSMesaContext, kept out of this header so GL stays in one file

namespace hallway::render {

// Colour cells for a texture. Row 0 is the BOTTOM row (GL and map-frame convention).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
};

class GlCanvas {
 public:
  GlCanvas(int width_px, int height_px, int supersample);
  ~GlCanvas();
  GlCanvas(const GlCanvas&) = delete;
  GlCanvas& operator=(const GlCanvas&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  int supersample() const { return supersample_; }

  void clear(Color c);
  // Restricts drawing to r (GL scissor); reset_clip() lifts it.
  void set_clip(const PixelRect& r);
  void reset_clip();

  void fill_rect(const Box& b, Color c);
  void outline_rect(const Box& b, Color c, double width_px);
  // A connected line with round joins; width in output pixels.
  void polyline(const std::vector<Vec2>& points, Color c, double width_px);
  void segment(Vec2 a, Vec2 b, Color c, double width_px);
  void disc(Vec2 centre, double radius_px, Color c);
  // Nearest-neighbour texture filling dest; tiles images larger than GL's texture limit.
  void image(const RgbImage& img, const Box& dest);

  // Waits for GL, flips rows (OSMesa's row 0 is the bottom), averages down, returns BGR.
  cv::Mat to_bgr() const;

 private:
  void image_tile(const RgbImage& img, int col0, int row0, int cols, int rows, const Box& dest);

  int width_px_ = 0;
  int height_px_ = 0;
  int supersample_ = 1;
  std::vector<std::uint8_t> pixels_;
  osmesa_context* context_ = nullptr;
  std::string error_;
};

}  // namespace hallway::render
