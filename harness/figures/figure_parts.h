// The parts of a results folder's figures (figures.h) shared by its two files: figures.cpp (the
// trajectory figures and which figures a folder gets) and plots.cpp (the line plots: errors as
// small multiples, agreement, kidnaps, a sweep's lines).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness/eval/trajectory_error.h"
#include "harness/formats/trajectory_io.h"
#include "localizer/pose2.h"
#include "render/figures.h"

namespace hallway::harness::figure_parts {

render::Color variant_color(const std::string& name);
void check(const render::RenderResult& r);

// The error curves of the error figures: per variant, x (the distance travelled, m) and the
// errors there.
struct ErrorCurves {
  std::string x_label;
  std::string where;  // appended to the titles, e.g. " at the held-out keyframes"
  std::vector<std::string> variants;
  std::map<std::string, std::vector<double>> x;
  std::map<std::string, PoseErrors> errors;
};

// The distance travelled along a path at each of its poses (0 at the first). A step of more than
// max_step_m is a jump, not travel, and adds nothing: a kidnap's, between a simulated run's poses
// (kTeleportStepM; a scan period at 5 m/s is a few decimetres).
constexpr double kTeleportStepM = 1.0;
std::vector<double> distance_travelled(const std::vector<localizer::Pose2>& path, double max_step_m);

// translation_error.png and rotation_error.png: one strip per variant, one y axis, against curves.x.
void draw_error_figures(const std::filesystem::path& dir, const std::string& name, const ErrorCurves& curves,
                        const render::FigureOptions& opt, std::vector<std::string>& written);
// kidnap.png of a run with kidnaps.csv (nothing without one).
void draw_kidnap_figure(const std::filesystem::path& dir, const std::string& name, const std::vector<double>& stamps,
                        const std::vector<localizer::Pose2>& truth, const PerScan& table, int width_px,
                        std::vector<std::string>& written);
// agreement.png of a replay without a reference (nothing with fewer than two localizers).
void draw_agreement_figure(const std::filesystem::path& dir, const std::string& name, const PerScan& table,
                           int width_px, std::vector<std::string>& written);

}  // namespace hallway::harness::figure_parts
