#include "render/gl_canvas.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace hallway::render {

namespace {

// Smooth points and lines are exact in llvmpipe up to 255 px; discs stay below that.
constexpr double kMaxPointPx = 255.0;

void set_color(Color c) { glColor4ub(c.r, c.g, c.b, 255); }

void set_fixed_state() {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_DITHER);  // flat colours must stay exact: tests and readers compare them
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_POINT_SMOOTH);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

}  // namespace

GlCanvas::GlCanvas(int width_px, int height_px, int supersample)
    : width_px_(width_px), height_px_(height_px), supersample_(std::max(1, supersample)) {
  const int w = width_px_ * supersample_, h = height_px_ * supersample_;
  GLint max_w = 0, max_h = 0;
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (context_ == nullptr) {
    error_ = "OSMesa could not create a context";
    return;
  }
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if (w < 1 || h < 1 || (max_w > 0 && w > max_w) || (max_h > 0 && h > max_h)) {
    error_ = "canvas of " + std::to_string(w) + " x " + std::to_string(h) + " px is outside what OSMesa supports";
    return;
  }
  pixels_.assign(size_t(w) * size_t(h) * 4, 0);
  if (!OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, w, h)) {
    error_ = "OSMesa could not make its context current";
    return;
  }
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Output pixels, row down: the supersampling lives only in the viewport and the widths.
  glOrtho(0.0, width_px_, height_px_, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  set_fixed_state();
}

GlCanvas::~GlCanvas() {
  if (context_ != nullptr) OSMesaDestroyContext(context_);
}

void GlCanvas::clear(Color c) {
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void GlCanvas::set_clip(const PixelRect& r) {
  glEnable(GL_SCISSOR_TEST);
  // GL's scissor counts rows from the bottom, in supersampled pixels.
  const int s = supersample_;
  glScissor(r.x * s, (height_px_ - r.y - r.h) * s, std::max(0, r.w) * s, std::max(0, r.h) * s);
}

void GlCanvas::reset_clip() { glDisable(GL_SCISSOR_TEST); }

void GlCanvas::fill_rect(const Box& b, Color c) {
  set_color(c);
  glBegin(GL_QUADS);
  glVertex2d(b.x0, b.y0);
  glVertex2d(b.x1, b.y0);
  glVertex2d(b.x1, b.y1);
  glVertex2d(b.x0, b.y1);
  glEnd();
}

void GlCanvas::outline_rect(const Box& b, Color c, double width_px) {
  polyline({{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}, {b.x0, b.y0}}, c, width_px);
}

void GlCanvas::polyline(const std::vector<Vec2>& points, Color c, double width_px) {
  if (points.size() < 2) return;
  const double w = std::clamp(width_px * supersample_, 1.0, kMaxPointPx);
  set_color(c);
  glLineWidth(float(w));
  glBegin(GL_LINE_STRIP);
  for (const Vec2& p : points) glVertex2d(p.x, p.y);
  glEnd();
  // Wide GL lines leave notches at joins; a smooth point of the same width fills each one.
  if (w < 2.5) return;
  glPointSize(float(w));
  glBegin(GL_POINTS);
  for (size_t i = 1; i + 1 < points.size(); ++i) glVertex2d(points[i].x, points[i].y);
  glEnd();
}

void GlCanvas::segment(Vec2 a, Vec2 b, Color c, double width_px) { polyline({a, b}, c, width_px); }

void GlCanvas::disc(Vec2 centre, double radius_px, Color c) {
  set_color(c);
  glPointSize(float(std::clamp(2.0 * radius_px * supersample_, 1.0, kMaxPointPx)));
  glBegin(GL_POINTS);
  glVertex2d(centre.x, centre.y);
  glEnd();
}

void GlCanvas::image(const RgbImage& img, const Box& dest) {
  if (img.width <= 0 || img.height <= 0) return;
  GLint max_tex = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_tex);
  const int tile = std::clamp(int(max_tex), 64, 4096);
  for (int row0 = 0; row0 < img.height; row0 += tile) {
    for (int col0 = 0; col0 < img.width; col0 += tile) {
      image_tile(img, col0, row0, std::min(tile, img.width - col0), std::min(tile, img.height - row0), dest);
    }
  }
}

void GlCanvas::image_tile(const RgbImage& img, int col0, int row0, int cols, int rows, const Box& dest) {
  std::vector<std::uint8_t> texels(size_t(cols) * size_t(rows) * 3);
  for (int r = 0; r < rows; ++r) {
    const auto* src = &img.rgb[(size_t(row0 + r) * size_t(img.width) + size_t(col0)) * 3];
    std::copy(src, src + size_t(cols) * 3, &texels[size_t(r) * size_t(cols) * 3]);
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, cols, rows, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
  // Texture row 0 is the bottom of the image, and rows grow upwards while screen rows grow down.
  const double sx = (dest.x1 - dest.x0) / img.width, sy = (dest.y1 - dest.y0) / img.height;
  const double x0 = dest.x0 + col0 * sx, x1 = dest.x0 + (col0 + cols) * sx;
  const double y_bottom = dest.y1 - row0 * sy, y_top = dest.y1 - (row0 + rows) * sy;
  glDisable(GL_BLEND);
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glTexCoord2d(0, 0), glVertex2d(x0, y_bottom);
  glTexCoord2d(1, 0), glVertex2d(x1, y_bottom);
  glTexCoord2d(1, 1), glVertex2d(x1, y_top);
  glTexCoord2d(0, 1), glVertex2d(x0, y_top);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glDeleteTextures(1, &tex);
}

cv::Mat GlCanvas::to_bgr() const {
  glFinish();
  const int s = supersample_;
  // A view of pixels_, no copy. Averaging down before flipping keeps the full-size passes to one.
  const cv::Mat rgba(height_px_ * s, width_px_ * s, CV_8UC4, const_cast<std::uint8_t*>(pixels_.data()));
  cv::Mat small, flipped, bgr;
  if (s > 1) {
    cv::resize(rgba, small, cv::Size(width_px_, height_px_), 0, 0, cv::INTER_AREA);
  } else {
    small = rgba;
  }
  cv::flip(small, flipped, 0);
  cv::cvtColor(flipped, bgr, cv::COLOR_RGBA2BGR);
  return bgr;
}

}  // namespace hallway::render
