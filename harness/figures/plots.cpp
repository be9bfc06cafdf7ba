// The line plots of a results folder (figure_parts.h): the error figures and agreement.png as
// small multiples, kidnap.png, and the sweep's lines (figures.h write_line_plots_png).
#include <algorithm>
#include <cmath>
#include <optional>

#include "harness/eval/report_writer.h"
#include "harness/figures/figure_parts.h"
#include "harness/figures/figures.h"
#include "harness/formats/csv.h"
#include "harness/formats/errors.h"

namespace hallway::harness {

namespace fs = std::filesystem;

namespace figure_parts {

// The colour of a trajectory in every figure: ground truth red, csm blue, csm_linefit indigo
// (the paper's figs 8-9), the others distinct.
render::Color variant_color(const std::string& name) {
  static const std::map<std::string, render::Color> fixed{{"ground_truth", {220, 30, 30}}, {"csm", {30, 90, 220}},
                                                          {"csm_linefit", {75, 0, 130}},   {"odometry", {240, 150, 20}},
                                                          {"icp_ransac", {20, 160, 60}},   {"csm_info", {0, 170, 190}}};
  if (const auto it = fixed.find(name); it != fixed.end()) return it->second;
  // Others: a stable colour from the name.
  std::uint32_t h = 2166136261u;
  for (const char c : name) h = (h ^ std::uint8_t(c)) * 16777619u;
  return {std::uint8_t(60 + h % 150), std::uint8_t(60 + (h >> 8) % 150), std::uint8_t(60 + (h >> 16) % 150)};
}

// A figure that cannot be drawn or written is an environment failure (no GL, an unwritable file).
void check(const render::RenderResult& r) {
  if (!r.ok) throw IoError(r.error);
}

std::vector<double> distance_travelled(const std::vector<localizer::Pose2>& path, double max_step_m) {
  std::vector<double> d;
  double at = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      const double step = std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
      if (std::isfinite(step) && step <= max_step_m) at += step;
    }
    d.push_back(at);
  }
  return d;
}

namespace {

// Small multiples: one strip per variant, stacked, every strip on the y axis of the largest value,
// so that four variants drawn over each other no longer hide all but the last, and a strip that
// looks flat next to another is flatter. The figure's title goes on the first strip, the x axis
// title under the last.
std::vector<render::PlotFigure> small_multiples(const std::string& title, const std::string& x_label,
                                                const std::string& y_label, std::vector<render::Series> series) {
  double top = 0.0;
  for (const render::Series& s : series)
    for (const double y : s.y)
      if (std::isfinite(y)) top = std::max(top, y);
  std::vector<render::PlotFigure> strips;
  for (std::size_t i = 0; i < series.size(); ++i) {
    render::PlotFigure f;
    f.title = i == 0 ? title : "";
    f.x_label = i + 1 == series.size() ? x_label : "";
    f.y_label = y_label;
    f.series = {series[i]};
    f.y_max = top > 0.0 ? 1.05 * top : 1.0;
    f.aspect = 0.11;
    strips.push_back(f);
  }
  return strips;
}

}  // namespace

void draw_error_figures(const fs::path& dir, const std::string& name, const ErrorCurves& curves,
                        const render::FigureOptions& opt, std::vector<std::string>& written) {
  // Dead reckoning drifts by metres and would flatten the localizers' centimetre curves to the
  // axis; its RMSE stays in report.md.
  const bool omit_odometry = curves.variants.size() > 1 && std::find(curves.variants.begin(), curves.variants.end(),
                                                                     "odometry") != curves.variants.end();
  const std::string note = omit_odometry ? "; odometry omitted" : "";
  std::vector<render::Series> trans, rot;
  for (const auto& v : curves.variants) {
    if (omit_odometry && v == "odometry") continue;
    const PoseErrors& e = curves.errors.at(v);
    trans.push_back({v + format_number(" (RMSE %.4f m)", rmse(e.translation_m)), variant_color(v), curves.x.at(v),
                     e.translation_m});
    rot.push_back({v + format_number(" (RMSE %.3f deg)", rmse(e.rotation_deg)), variant_color(v), curves.x.at(v),
                   e.rotation_deg});
  }
  const std::string per = " (eq 11; shared y axis" + note + ")";
  const auto t = small_multiples(name + ": translation error" + curves.where + per, curves.x_label, "error [m]", trans);
  const auto r = small_multiples(name + ": rotation error" + curves.where + " (eq 12; shared y axis" + note + ")",
                                 curves.x_label, "error [deg]", rot);
  check(render::write_plot_stack_png(t, opt, (dir / "translation_error.png").string()));
  check(render::write_plot_stack_png(r, opt, (dir / "rotation_error.png").string()));
  written.push_back("translation_error.png");
  written.push_back("rotation_error.png");
}

// kidnap.png of a run with kidnaps.csv: translation error over time per variant, the kidnap
// instants as black verticals, each variant's detection (ticks at the top) and recovery (ticks at
// the bottom) in its colour. The trajectory figure shows the jumps (ground truth's straight
// segments between the kidnap poses).
void draw_kidnap_figure(const fs::path& dir, const std::string& name, const std::vector<double>& stamps,
                        const std::vector<localizer::Pose2>& truth, const PerScan& table, int width_px,
                        std::vector<std::string>& written) {
  const fs::path path = dir / "kidnaps.csv";
  if (!fs::exists(path)) return;
  const CsvTable t = read_csv(path);
  if (t.columns.size() < 5 || (t.columns.size() - 5) % 2 != 0 || t.columns[1] != "at_s")
    throw std::runtime_error(path.string() +
                             ":1: expected the header event,at_s,x,y,theta_deg and two columns per variant");
  render::PlotFigure fig;
  fig.title = name + ": translation error over time and the kidnaps";
  fig.x_label = "time [s]";
  fig.y_label = "translation error [m]";
  double y_max = 0.0;
  std::vector<std::string> shown;
  for (const auto& v : table.variants) {
    if (v == "odometry") continue;
    const PoseErrors e = pose_errors(table.poses.at(v), truth);
    for (const double err_m : e.translation_m) y_max = std::max(y_max, err_m);
    fig.series.push_back({v, variant_color(v), stamps, e.translation_m});
    shown.push_back(v);
  }
  if (y_max <= 0.0) y_max = 1.0;
  render::Series kidnaps{"kidnap", {0, 0, 0}, {}, {}};
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double at = csv_number(t, r, 1);
    kidnaps.x.insert(kidnaps.x.end(), {at, at, NAN});
    kidnaps.y.insert(kidnaps.y.end(), {0.0, y_max, NAN});
  }
  fig.series.push_back(kidnaps);
  for (const auto& v : shown) {
    const auto c = std::find(t.columns.begin(), t.columns.end(), v + ".detected_at_s");
    if (c == t.columns.end()) continue;
    const std::size_t col = std::size_t(c - t.columns.begin());
    render::Series ticks{v + " detected (top) / recovered (bottom)", variant_color(v), {}, {}};
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (const std::optional<double> detected = csv_optional_number(t, r, col)) {
        ticks.x.insert(ticks.x.end(), {*detected, *detected, NAN});
        ticks.y.insert(ticks.y.end(), {0.92 * y_max, y_max, NAN});
      }
      if (const std::optional<double> recovered = csv_optional_number(t, r, col + 1)) {
        ticks.x.insert(ticks.x.end(), {*recovered, *recovered, NAN});
        ticks.y.insert(ticks.y.end(), {0.0, 0.08 * y_max, NAN});
      }
    }
    fig.series.push_back(ticks);
  }
  render::FigureOptions opt;
  opt.width_px = width_px;
  check(render::write_plot_png(fig, opt, (dir / "kidnap.png").string()));
  written.push_back("kidnap.png");
}

// agreement.png of a replay without a reference: each variant's distance from the first localizer
// (csm when it ran) at the scans where both hold a pose, against the distance that one travelled;
// small multiples. Scans where either is lost (an unknown start's scans before its first fix
// among them) are gaps, as the agreement metric leaves them out: a lost pose's metres would set
// the shared y axis and flatten every strip.
void draw_agreement_figure(const fs::path& dir, const std::string& name, const PerScan& table, int width_px,
                           std::vector<std::string>& written) {
  std::vector<std::string> localizers;
  for (const auto& v : table.variants)
    if (v != "odometry") localizers.push_back(v);
  if (localizers.size() < 2) return;
  const auto csm = std::find(localizers.begin(), localizers.end(), "csm");
  const std::string base = csm != localizers.end() ? *csm : localizers.front();
  const std::vector<localizer::Pose2>& b = table.poses.at(base);
  const std::vector<double> travelled = distance_travelled(b, kTeleportStepM);
  std::vector<render::Series> series;
  for (const auto& v : localizers) {
    if (v == base) continue;
    render::Series s{v, variant_color(v), travelled, {}};
    for (std::size_t i = 0; i < b.size(); ++i) {
      const localizer::Pose2& p = table.poses.at(v)[i];
      const bool held = !table.lost.at(v)[i] && !table.lost.at(base)[i];
      s.y.push_back(held ? std::hypot(p.x - b[i].x, p.y - b[i].y) : NAN);
    }
    series.push_back(s);
  }
  render::FigureOptions opt;
  opt.width_px = width_px;
  const auto strips =
      small_multiples(name + ": distance from " + base + " where both hold a pose (no reference; shared y axis)",
                      "distance travelled [m] (along " + base + ")", "distance [m]", series);
  check(render::write_plot_stack_png(strips, opt, (dir / "agreement.png").string()));
  written.push_back("agreement.png");
}

}  // namespace figure_parts

void write_line_plots_png(const std::vector<LinePlot>& plots, const std::string& png) {
  std::vector<render::PlotFigure> figures;
  for (const LinePlot& p : plots) {
    render::PlotFigure f;
    f.title = p.title;
    f.x_label = p.x_label;
    f.y_label = p.y_label;
    for (const LinePlot::Series& s : p.series)
      f.series.push_back({s.variant, figure_parts::variant_color(s.variant), s.x, s.y});
    figures.push_back(f);
  }
  figure_parts::check(render::write_plot_stack_png(figures, render::FigureOptions{}, png));
}

}  // namespace hallway::harness
