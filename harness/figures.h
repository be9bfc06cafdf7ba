// The figures of a results folder, drawn from its saved files alone (map.yaml/map.pgm,
// per_scan.csv, and ground_truth.tum of a simulated run or keyframes.csv of a log replay), so
// `hallway figures DIR` redraws exactly what a run or a replay drew.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/figures.h"

namespace hallway::harness {

// The colour of a trajectory in every figure: ground truth red, csm blue, csm_linefit indigo
// (the paper's figs 8-9), the others distinct.
render::Color variant_color(const std::string& name);

// Draws trajectory.png, translation_error.png, rotation_error.png, environment.png and, where
// both CSM- and ICP-based fusion ran, fusion_comparison.png. A run's errors are taken at every pose
// against ground_truth.tum; a replay's (a folder with keyframes.csv) at the held-out keyframes,
// and its trajectory figure shows the keyframes as dots. Returns the file names written.
// Throws std::runtime_error naming the file when a saved file is missing or malformed.
// name titles the figures (default: the folder's name).
std::vector<std::string> draw_results_figures(const std::filesystem::path& dir, int width_px = 1600,
                                              const std::string& name = "");

}  // namespace hallway::harness

namespace hallway::harness {

// world.png of a world file: its rasterized map at 0.05 m, for checking a world by eye. Returns
// the path written: out_dir/world.png.
std::string draw_world_figure(const std::string& world_yaml, const std::filesystem::path& out_dir, int width_px = 1600);

}  // namespace hallway::harness
