// The band layout shared by the axes figures, outside in:
//   title / legend / [y title | y tick labels | plot] / x tick labels / x title (+ scale bar).
// Columns come first (they fix the plot's width, and so its scale); rows follow once the figure
// has chosen the plot's height.
#pragma once

#include "render/figures.h"
#include "render/style.h"

namespace hallway::render {

struct BandSpec {
  PixelRect panel;  // x, y and w are used; the height is the result of layout_rows
  bool title = false;
  bool y_title = true;
  bool x_axis = true;  // x tick labels and x title rows
  int y_labels_w = 0;  // widest y tick label (or row label)
  int legend_h = 0;
};

void layout_columns(const BandSpec& spec, const Style& style, FigureBands& bands);
// Returns the total height of the panel.
int layout_rows(const BandSpec& spec, int plot_h, const Style& style, FigureBands& bands);

}  // namespace hallway::render
