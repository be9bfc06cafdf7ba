// An external localizer for `hallway run|replay --external NAME=COMMAND`: one of hallway's own
// variants (csm by default) behind the line protocol of docs/external-protocol.md, as a
// starting point for wrapping your own. It reads the map once, the start pose, then per scan an
// ODOM and a ROBOTLASER1 line, and answers each scan with "x y theta" (T_map_base). It speaks
// either version: under version 2 (`--external-protocol 2`) it answers `ready` once its map and
// likelihood field are built, and adds its tracking state (`tracking` or `lost`) to each answer.
//   external_csm [VARIANT]      VARIANT: one of hallway's variants, e.g. csm, csm_linefit
// Diagnostics go to stderr; stdout carries only the answers.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "harness/formats/carmen_log.h"
#include "localizer/likelihood_field.h"
#include "localizer/variants.h"
#include "sim/map_server.h"

namespace {

int fail(const std::string& why) {
  std::cerr << "external_csm: " << why << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hallway;
  const std::string variant = argc > 1 ? argv[1] : "csm";
  if (!localizer::is_variant_name(variant)) return fail("unknown variant '" + variant + "'");
  std::string line, word;
  if (!std::getline(std::cin, line) || (line != "hallway-external 1" && line != "hallway-external 2"))
    return fail("expected 'hallway-external 1' or 'hallway-external 2'");
  const bool v2 = line == "hallway-external 2";
  if (!std::getline(std::cin, line) || line.rfind("map ", 0) != 0) return fail("expected 'map PATH'");
  const localizer::OccupancyGrid grid = sim::load_ros_map(line.substr(4));
  const localizer::LocalizerConfig config;
  const localizer::LikelihoodField field = localizer::make_likelihood_field(grid, config.field);
  const auto tracker = localizer::make_localizer(variant, config, field);
  if (!std::getline(std::cin, line) || line.rfind("start ", 0) != 0) return fail("expected 'start X Y THETA'");
  const std::string start = line.substr(6);
  // The ODOM line after `start`: the odometry at the start pose.
  if (!std::getline(std::cin, line) || line.rfind("ODOM ", 0) != 0) return fail("expected the start's ODOM line");
  const harness::CarmenLog first = harness::parse_carmen_log(line + "\n", "stdin");
  const localizer::Pose2 odom0 = first.odoms.front().pose;
  std::istringstream in(start);
  localizer::Pose2 T_map_base;
  if (start == "unknown")
    tracker->reset_unknown(odom0);
  else if (in >> T_map_base.x >> T_map_base.y >> T_map_base.theta)
    tracker->reset(T_map_base, odom0);
  else
    return fail("bad start line '" + start + "'");
  if (v2) {  // the start-up is done: from here on every answer is timed
    std::printf("ready\n");
    std::fflush(stdout);
  }
  std::string odom_line;
  while (std::getline(std::cin, line)) {
    if (line == "end") return 0;
    if (line.rfind("ODOM ", 0) == 0) {
      odom_line = line;
      continue;
    }
    // A scan, with the ODOM line before it: hallway's own CARMEN reader gives the scan (its mount
    // from the laser and robot poses) and the odometry at it.
    const harness::CarmenLog log = harness::parse_carmen_log(odom_line + "\n" + line + "\n", "stdin");
    if (log.scans.size() != 1) return fail("expected one ROBOTLASER1 line per scan");
    const harness::CarmenScan& s = log.scans.front();
    const localizer::Estimate e = tracker->update(s.scan, s.odom);
    const localizer::Pose2& p = e.pose;
    if (v2)
      std::printf("%.9g %.9g %.9g %s\n", p.x, p.y, p.theta,
                  e.state == localizer::TrackState::kLost ? "lost" : "tracking");
    else
      std::printf("%.9g %.9g %.9g\n", p.x, p.y, p.theta);
    std::fflush(stdout);
  }
  return fail("input ended without 'end'");
}
