#include "render/bands.h"

#include <algorithm>

namespace hallway::render {

void layout_columns(const BandSpec& spec, const Style& style, FigureBands& bands) {
  const int left = spec.panel.x + style.pad();
  const int title_w = spec.y_title ? style.line() : 0;
  const int labels_x = left + title_w + (spec.y_title ? style.gap() : 0);
  const int plot_x = labels_x + spec.y_labels_w + style.tick() + style.gap();
  // Room on the right for half of the last x tick label.
  const int right = spec.panel.x + spec.panel.w - style.px(1.5);
  bands.panel.x = spec.panel.x;
  bands.panel.w = spec.panel.w;
  bands.y_title = {left, 0, title_w, 0};
  bands.y_tick_labels = {labels_x, 0, spec.y_labels_w, 0};
  bands.plot.x = plot_x;
  bands.plot.w = std::max(1, right - plot_x);
}

int layout_rows(const BandSpec& spec, int plot_h, const Style& style, FigureBands& bands) {
  int y = spec.panel.y + style.pad();
  const int title_h = spec.title ? style.title_line() : 0;
  bands.title = {bands.panel.x, y, bands.panel.w, title_h};
  y += title_h + (spec.title ? style.gap() : 0);
  bands.legend = {bands.plot.x, y, bands.plot.w, spec.legend_h};
  // The top y tick label is centred on the plot's top edge: keep half a line clear above it.
  y += spec.legend_h + style.line() / 2;
  bands.plot.y = y;
  bands.plot.h = std::max(1, plot_h);
  bands.y_title.y = bands.y_tick_labels.y = bands.plot.y - style.line() / 2;
  bands.y_title.h = bands.y_tick_labels.h = bands.plot.h + style.line();
  y += bands.plot.h + style.tick() + style.gap();
  const int row_h = spec.x_axis ? style.line() : 0;
  bands.x_tick_labels = {bands.plot.x, y, bands.plot.w, row_h};
  y += row_h;
  bands.x_title = {bands.plot.x, y, bands.plot.w, row_h};
  y += row_h + style.pad() / 2;
  bands.panel.y = spec.panel.y;
  bands.panel.h = y - spec.panel.y;
  return bands.panel.h;
}

}  // namespace hallway::render
