// The figures of a hallway built without render/ (CMake HALLWAY_BUILD_RENDER=OFF, no OSMesa):
// every request for a figure is an environment failure (exit 3) that says how to get them.
#include "harness/figures/figures.h"
#include "harness/formats/staged_dir.h"

namespace hallway::harness {
namespace {

[[noreturn]] void not_built(const std::string& what) {
  throw IoError("cannot draw " + what +
                ": this hallway was built without figures (HALLWAY_BUILD_RENDER=OFF); reconfigure with "
                "-DHALLWAY_BUILD_RENDER=ON (needs libosmesa6-dev)");
}

}  // namespace

bool figures_built() { return false; }

std::vector<std::string> draw_results_figures(const std::filesystem::path& dir, int, const std::string&) {
  not_built("the figures of " + dir.string());
}

std::string draw_world_figure(const std::string& world_yaml, const std::filesystem::path&, int) {
  not_built("the world figure of " + world_yaml);
}

void write_line_plots_png(const std::vector<LinePlot>&, const std::string& png) { not_built(png); }

}  // namespace hallway::harness
