// The public entry points: validate options, draw, write, time. Nothing here prints; every
// failure (including exceptions from OpenCV or allocation) comes back in RenderResult.
#include "render/figures.h"

#include <chrono>
#include <exception>
#include <functional>

#include "render/drawing.h"
#include "render/png_file.h"

namespace hallway::render {

namespace {

std::string check_options(const FigureOptions& opt) {
  if (opt.width_px < kMinWidthPx || opt.width_px > kMaxWidthPx) {
    return "width_px " + std::to_string(opt.width_px) + " is outside [" + std::to_string(kMinWidthPx) + ", " +
           std::to_string(kMaxWidthPx) + "]";
  }
  return "";
}

RenderResult render_to(const FigureOptions& opt, const std::string& png_path, const std::function<Drawn()>& draw) {
  const auto start = std::chrono::steady_clock::now();
  RenderResult r;
  try {
    r.error = check_options(opt);
    if (r.error.empty()) {
      const Drawn d = draw();
      r.error = d.error;
      if (r.error.empty()) {
        r.width_px = d.bgr.cols;
        r.height_px = d.bgr.rows;
        r.error = write_png(d.bgr, png_path);
      }
    }
  } catch (const std::exception& e) {
    r.error = std::string("rendering failed: ") + e.what();
  }
  if (!r.error.empty() && r.error.find(png_path) == std::string::npos) {
    r.error += " (for '" + png_path + "')";
  }
  r.ok = r.error.empty();
  r.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace

RenderResult write_trajectory_png(const TrajectoryFigure& fig, const FigureOptions& opt, const std::string& png_path) {
  return render_to(opt, png_path, [&] { return draw_trajectory(fig, opt); });
}

RenderResult write_trajectory_panels_png(const std::vector<TrajectoryFigure>& panels, const FigureOptions& opt,
                                         const std::string& png_path) {
  return render_to(opt, png_path, [&] { return draw_trajectory_panels(panels, opt); });
}

RenderResult write_plot_png(const PlotFigure& fig, const FigureOptions& opt, const std::string& png_path) {
  return render_to(opt, png_path, [&] { return draw_plot(fig, opt); });
}

RenderResult write_plot_stack_png(const std::vector<PlotFigure>& plots, const FigureOptions& opt,
                                  const std::string& png_path) {
  return render_to(opt, png_path, [&] {
    Drawn all;
    if (plots.empty()) all.error = "no plots to draw";
    std::vector<cv::Mat> parts;
    for (const PlotFigure& p : plots) {
      Drawn d = draw_plot(p, opt);
      if (!d.error.empty()) return d;
      parts.push_back(d.bgr);
    }
    if (!parts.empty()) cv::vconcat(parts, all.bgr);
    return all;
  });
}

RenderResult write_strip_png(const StripFigure& fig, const FigureOptions& opt, const std::string& png_path) {
  return render_to(opt, png_path, [&] { return draw_strip(fig, opt); });
}

}  // namespace hallway::render
