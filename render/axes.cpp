#include "render/axes.h"

#include <algorithm>
#include <cmath>

#include "render/ticks.h"

namespace hallway::render {

namespace {

// The lowest y label and the leftmost x label meet at the plot's lower-left corner; they would
// read as one number ("-1.0-1.0") if their boxes came within half a gap of each other.
bool corner_clash(const Axes& a, const Style& style) {
  if (a.y_ticks.values.empty() || a.x_ticks.values.empty()) return false;
  const TextStyle ts = style.label();
  const double y_label_bottom = a.y.to_px(a.y_ticks.values.front()) + measure_text("0", ts).cap / 2.0;
  const double y_label_right = a.bands.y_tick_labels.x + a.bands.y_tick_labels.w;
  const double x_label_left = a.x.to_px(a.x_ticks.values.front()) - measure_text(a.x_ticks.labels.front(), ts).w / 2.0;
  const double margin = style.gap() / 2.0;
  return y_label_bottom + margin > a.bands.x_tick_labels.y && x_label_left - margin < y_label_right;
}

}  // namespace

AxisTicks make_ticks(double lo, double hi, double step) {
  AxisTicks t;
  t.step = step;
  t.values = tick_values(lo, hi, step);
  const int decimals = decimals_for_step(step);
  for (double v : t.values) t.labels.push_back(format_tick(v, decimals));
  return t;
}

int widest_label(const AxisTicks& ticks, const Style& style) {
  int w = 0;
  for (const std::string& s : ticks.labels) w = std::max(w, measure_text(s, style.label()).w);
  return w;
}

double x_tick_step(double lo, double hi, double px_per_unit, const Style& style) {
  if (!(px_per_unit > 0.0) || !(hi > lo)) return 1.0;
  double step = nice_step_at_least(5.0 * style.font / px_per_unit);
  // Widen until the widest label plus a font of space fits between neighbours.
  for (int i = 0; i < 60; ++i) {
    const AxisTicks t = make_ticks(lo, hi, step);
    if (widest_label(t, style) + style.font <= step * px_per_unit) break;
    step = nice_step_at_least(step * 1.5);
  }
  return step;
}

double y_tick_step(double px_per_unit, const Style& style) {
  if (!(px_per_unit > 0.0)) return 1.0;
  return nice_step_at_least(2.5 * style.font / px_per_unit);
}

void draw_grid(GlCanvas& canvas, const Axes& axes, const Style& style) {
  const PixelRect& p = axes.bands.plot;
  for (double v : axes.y_ticks.values) {
    const double y = axes.y.to_px(v);
    canvas.segment({double(p.x), y}, {double(p.x + p.w), y}, style.grid, 1.0);
  }
}

void draw_x_axis(GlCanvas& canvas, const Axes& axes, const Style& style, std::vector<TextItem>& texts) {
  const PixelRect& p = axes.bands.plot;
  const double bottom = p.y + p.h, w = style.axis_width();
  for (size_t i = 0; i < axes.x_ticks.values.size(); ++i) {
    const double x = axes.x.to_px(axes.x_ticks.values[i]);
    canvas.segment({x, bottom}, {x, bottom + style.tick()}, style.axis, w);
    add_text(texts, axes.x_ticks.labels[i], {x, double(axes.bands.x_tick_labels.y)}, HAlign::kCentre, VAlign::kTop,
             style.label());
  }
  const PixelRect& t = axes.bands.x_title;
  add_text(texts, fit_text(axes.x_title, t.w, style.label()), {t.x + t.w / 2.0, t.y + t.h / 2.0}, HAlign::kCentre,
           VAlign::kMiddle, style.label());
}

void draw_axes(GlCanvas& canvas, const Axes& axes, const Style& style, std::vector<TextItem>& texts) {
  const PixelRect& p = axes.bands.plot;
  const double w = style.axis_width();
  canvas.outline_rect(to_box(p), style.axis, w);
  draw_x_axis(canvas, axes, style, texts);
  const double left = p.x, label_right = axes.bands.y_tick_labels.x + axes.bands.y_tick_labels.w;
  const size_t first_label = corner_clash(axes, style) ? 1 : 0;
  for (size_t i = 0; i < axes.y_ticks.values.size(); ++i) {
    const double y = axes.y.to_px(axes.y_ticks.values[i]);
    canvas.segment({left - style.tick(), y}, {left, y}, style.axis, w);
    if (i < first_label) continue;
    add_text(texts, axes.y_ticks.labels[i], {label_right, y}, HAlign::kRight, VAlign::kMiddle, style.label());
  }
  const PixelRect& t = axes.bands.y_title;
  // Vertical text is only drawn whole, so it is shortened to the axis' length first.
  add_text(texts, fit_text(axes.y_title, t.h, style.label()), {t.x + t.w / 2.0, p.y + p.h / 2.0}, HAlign::kCentre,
           VAlign::kMiddle, style.label(), true);
}

void add_title(const std::string& title, const FigureBands& bands, const Style& style, std::vector<TextItem>& texts) {
  const PixelRect& t = bands.title;
  add_text(texts, fit_text(title, t.w - 2 * style.pad(), style.title()), {t.x + t.w / 2.0, t.y + t.h / 2.0},
           HAlign::kCentre, VAlign::kMiddle, style.title());
}

void add_no_data(const FigureBands& bands, const Style& style, std::vector<TextItem>& texts) {
  const PixelRect& p = bands.plot;
  add_text(texts, "no data", {p.x + p.w / 2.0, p.y + p.h / 2.0}, HAlign::kCentre, VAlign::kMiddle, style.label());
}

}  // namespace hallway::render
