// The tests' short scenario: two legs in the office loop at 0.5 m/s, odometry and csm, a few
// seconds of simulation; written into a test's folder, with extra top-level lines appended.
#pragma once

#include <string>

#include "temp_dir.h"
#include "test_support.h"

namespace hallway::test {

// A short scenario in the office loop, written into dir; extra lines are appended.
inline std::string short_scenario(
    const TempDir& dir, const std::string& name, const std::string& extra = "",
    const std::string& route = "  speed_mps: 0.5\n  waypoints: [[8.0, 2.0], [8.0, 2.5]]\n") {
  const std::string world = source_path("worlds/office_loop.yaml");
  const std::string text =
      "world: " + world + "\nstart: [2.0, 2.0, 0.0]\nroute:\n" + route + "variants: [odometry, csm]\n" + extra;
  const std::string path = dir.file(name + ".yaml");
  write_file(path, text);
  return path;
}

}  // namespace hallway::test
