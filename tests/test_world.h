// A world with its map, field, Box2D copy and lidar, for the matching tests of several executables.
#pragma once

#include <optional>
#include <random>
#include <string>

#include "localizer/likelihood_field.h"
#include "localizer/occupancy_grid.h"
#include "sim/lidar.h"
#include "sim/simulation.h"
#include "sim/world_loader.h"
#include "test_support.h"

namespace hallway::test {

// The simulator with every noise source off (encoders, gyro, lidar).
inline sim::SimConfig noise_free_config() {
  sim::SimConfig c;
  c.encoders.scale_sigma = 0.0;
  c.encoders.slip_sigma_sqrt_m = 0.0;
  c.gyro.noise_sigma_rad_s = 0.0;
  c.gyro.bias_sigma_rad_s = 0.0;
  c.lidar.range_sigma_m = 0.0;
  c.lidar.bearing_sigma_rad = 0.0;
  return c;
}

struct Bench {
  sim::WorldDef world;
  localizer::OccupancyGrid grid;
  localizer::LikelihoodField field;
  b2World physics{b2Vec2(0.0f, 0.0f)};
  std::mt19937_64 rng{11};
  sim::Lidar lidar;
  std::optional<sim::RayCaster> caster;

  explicit Bench(const std::string& world_file, const sim::LidarDef& def = {})
      : world(sim::load_world(test::source_path(world_file))),
        grid(sim::world_map(world, 0.05)),
        field(localizer::make_likelihood_field(grid, {})),
        lidar(def, rng) {
    sim::add_static_geometry(physics, world.geometry);
    caster.emplace(physics);
  }
  localizer::LaserScan scan(const localizer::Pose2& pose) { return lidar.scan(*caster, pose, 0.0); }
};

}  // namespace hallway::test
