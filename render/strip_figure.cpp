// Strips along the pose index, one per variant: cell i is in the row's colour when flags[i] is
// set (e.g. "judged long straight"), light grey otherwise. Runs of set cells are drawn as one
// rectangle of at least one pixel, so that a single flagged pose among thousands stays visible.
#include <algorithm>
#include <cmath>

#include "render/axes.h"
#include "render/bands.h"
#include "render/drawing.h"
#include "render/gl_canvas.h"
#include "render/style.h"

namespace hallway::render {

namespace {

constexpr Color kCellOff{236, 236, 236};
constexpr Color kStripRim{200, 200, 200};

int cell_count(const StripFigure& fig) {
  size_t n = 0;
  for (const StripRow& r : fig.rows) n = std::max(n, r.flags.size());
  return int(std::min<size_t>(n, 1u << 30));
}

int labels_width(const StripFigure& fig, int width, const Style& style) {
  int w = 0;
  for (const StripRow& r : fig.rows) w = std::max(w, measure_text(r.label, style.label()).w);
  return std::min(w, width / 3);  // longer labels run off to the left edge rather than squeeze
}

void draw_runs(GlCanvas& canvas, const StripLayout& l, const PixelRect& strip, const StripRow& row) {
  const double cell_w = double(strip.w) / std::max(1, l.cells);
  for (size_t i = 0; i < row.flags.size();) {
    if (row.flags[i] == 0) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < row.flags.size() && row.flags[j] != 0) ++j;
    double x0 = strip.x + i * cell_w, x1 = strip.x + j * cell_w;
    if (x1 - x0 < 1.0) x0 = (x0 + x1) / 2 - 0.5, x1 = x0 + 1.0;
    canvas.fill_rect({x0, double(strip.y), x1, double(strip.y + strip.h)}, row.color);
    i = j;
  }
}

Axes strip_axes(const StripLayout& l, const StripFigure& fig) {
  Axes a;
  a.bands = l.bands;
  const PixelRect& p = l.bands.plot;
  // Cell i spans [i, i + 1): a tick at index k sits at the centre of its cell, k + 0.5.
  a.x = {-0.5, l.cells - 0.5, double(p.x), double(p.x + p.w)};
  a.x_ticks = make_ticks(0.0, std::max(0, l.cells - 1), l.x_tick_step);
  a.x_title = fig.x_label;
  return a;
}

}  // namespace

double StripLayout::to_column(double index) const {
  return bands.plot.x + (index + 0.5) * bands.plot.w / std::max(1, cells);
}

StripLayout strip_layout(const StripFigure& fig, const FigureOptions& opt) {
  const Style style(opt);
  StripLayout l;
  l.width_px = std::clamp(opt.width_px, kMinWidthPx, kMaxWidthPx);
  l.cells = cell_count(fig);
  BandSpec spec;
  spec.panel = {0, 0, l.width_px, 0};
  spec.title = !fig.title.empty();
  spec.y_title = false;
  spec.y_labels_w = labels_width(fig, l.width_px, style);
  layout_columns(spec, style, l.bands);
  const int row_h = style.px(1.4), gap = style.px(0.5);
  const int rows = std::max<int>(1, int(fig.rows.size()));
  l.height_px = layout_rows(spec, rows * row_h + (rows - 1) * gap, style, l.bands);
  for (size_t i = 0; i < fig.rows.size(); ++i) {
    l.rows.push_back({l.bands.plot.x, l.bands.plot.y + int(i) * (row_h + gap), l.bands.plot.w, row_h});
  }
  const double px_per_cell = double(l.bands.plot.w) / std::max(1, l.cells);
  l.x_tick_step = std::max(1.0, x_tick_step(0.0, std::max(1, l.cells - 1), px_per_cell, style));
  return l;
}

Drawn draw_strip(const StripFigure& fig, const FigureOptions& opt) {
  const Style style(opt);
  const StripLayout l = strip_layout(fig, opt);
  GlCanvas canvas(l.width_px, l.height_px, supersample_for(l.width_px, l.height_px));
  if (!canvas.ok()) return {{}, canvas.error()};
  canvas.clear(opt.background);
  std::vector<TextItem> texts;
  const double label_right = l.bands.y_tick_labels.x + l.bands.y_tick_labels.w;
  for (size_t i = 0; i < fig.rows.size(); ++i) {
    const PixelRect& strip = l.rows[i];
    canvas.fill_rect(to_box(strip), kCellOff);
    draw_runs(canvas, l, strip, fig.rows[i]);
    canvas.outline_rect(to_box(strip), kStripRim, 1.0);
    add_text(texts, fit_text(fig.rows[i].label, l.bands.y_tick_labels.w, style.label()),
             {label_right, strip.y + strip.h / 2.0}, HAlign::kRight, VAlign::kMiddle, style.label());
  }
  draw_x_axis(canvas, strip_axes(l, fig), style, texts);
  add_title(fig.title, l.bands, style, texts);
  if (fig.rows.empty()) add_no_data(l.bands, style, texts);
  Drawn d;
  d.bgr = canvas.to_bgr();
  draw_texts(d.bgr, texts);
  return d;
}

}  // namespace hallway::render
