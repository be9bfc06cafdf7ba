// Maps built from scans at known poses (mapping::build_from_scans, the real logs' keyframe maps):
// the insertion rules of LogOddsConfig, and a simulated corridor whose walls, seen by rays that run
// along them, stay in the map.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "localizer/occupancy_grid.h"
#include "mapping/log_odds_map.h"
#include "mapping/rasterize.h"
#include "sim/lidar.h"
#include "sim/simulation.h"
#include "sim/world.h"
#include "sim/world_loader.h"
#include "test_support.h"

using namespace hallway;
using localizer::OccupancyGrid;
using localizer::Pose2;

namespace {

// A laser at the origin of the map whose beams all point along +x (the cells on the x axis are
// centred on multiples of 0.05 m, so cell_of({x, 0}) is the cell of x).
localizer::LaserScan beams_along_x(const std::vector<float>& ranges_m, double range_max_m = 10.0) {
  localizer::LaserScan scan;
  scan.range_min_m = 0.1;
  scan.range_max_m = range_max_m;
  scan.ranges_m = ranges_m;
  return scan;
}

OccupancyGrid map_of(const std::vector<localizer::LaserScan>& scans, const mapping::LogOddsConfig& config = {}) {
  std::vector<mapping::ScanAtPose> at;
  for (const auto& scan : scans) at.push_back({&scan, {}});
  return mapping::build_from_scans(at, 0.05, config);
}

std::uint8_t value_at(const OccupancyGrid& grid, double x, double y) {
  const Eigen::Vector2i c = grid.cell_of({x, y});
  return grid.at(c.x(), c.y());
}

// A drive along the centre line of a corridor world, with scans every 0.25 m (the simulator's
// lidar: 270 deg, 541 beams, 20 m, range noise 0.012 m).
struct DriveDef {
  std::string world_file;
  double back_to_x_m = 69.0;  // heading +x from x = 1 to 69 m, then turned round, -x back to this x
  double shift_y_m = 0.0;     // the world moved by this across the corridor (wall faces off the cell centres)
  double pose_sigma_m = 0.0;  // noise of the mapping poses (x, y; none on the simulated ones)
  double pose_sigma_rad = 0.0;
};

struct CorridorDrive {
  sim::WorldDef world;
  sim::LidarDef lidar_def;
  std::vector<Pose2> poses;      // true
  std::vector<Pose2> map_poses;  // given to the map
  std::vector<localizer::LaserScan> scans;

  explicit CorridorDrive(const DriveDef& def) : world(sim::load_world(test::source_path(def.world_file))) {
    for (auto& polygon : world.geometry.polygons) {
      for (auto& v : polygon.vertices) v.y() += def.shift_y_m;
    }
    for (auto& circle : world.geometry.circles) circle.center.y() += def.shift_y_m;
    for (double x = 1.0; x <= 69.0; x += 0.25) poses.push_back({x, 0.0, 0.0});
    for (double x = 69.0; x >= def.back_to_x_m; x -= 0.25) poses.push_back({x, 0.0, localizer::kPi});
    b2World physics(b2Vec2(0.0f, 0.0f));
    sim::add_static_geometry(physics, world.geometry);
    sim::RayCaster caster(physics);
    std::mt19937_64 rng(7);
    sim::Lidar lidar(lidar_def, rng);
    std::normal_distribution<double> n(0.0, 1.0);
    for (const Pose2& pose : poses) {
      scans.push_back(lidar.scan(caster, pose, 0.0));
      map_poses.push_back({pose.x + def.pose_sigma_m * n(rng), pose.y + def.pose_sigma_m * n(rng),
                           pose.theta + def.pose_sigma_rad * n(rng)});
    }
  }

  OccupancyGrid map(const mapping::LogOddsConfig& config) const {
    std::vector<mapping::ScanAtPose> at;
    for (std::size_t k = 0; k < scans.size(); ++k) at.push_back({&scans[k], map_poses[k]});
    return mapping::build_from_scans(at, 0.05, config);
  }
};

bool free_cell(const OccupancyGrid& grid, const Eigen::Vector2i& c) {
  return grid.inside(c.x(), c.y()) && grid.at(c.x(), c.y()) == localizer::kFree;
}

// True when every cell of the 8-connected line from a to b, both included, is free.
bool line_free(const OccupancyGrid& grid, Eigen::Vector2i a, const Eigen::Vector2i& b) {
  const int dx = std::abs(b.x() - a.x()), dy = -std::abs(b.y() - a.y());
  const int sx = a.x() < b.x() ? 1 : -1, sy = a.y() < b.y() ? 1 : -1;
  for (int err = dx + dy;;) {
    if (!free_cell(grid, a)) return false;
    if (a == b) return true;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, a.x() += sx;
    if (e2 <= dx) err += dx, a.y() += sy;
  }
}

// The wall-face cells the drive saw: occupied cells of the world's raster with a free 4-neighbour
// that some laser position has in range and in its field of view, with a free line of sight to it.
std::vector<Eigen::Vector2i> seen_wall_faces(const CorridorDrive& drive, const OccupancyGrid& raster) {
  const Eigen::Vector2i steps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  std::vector<Eigen::Vector2i> faces;
  for (int iy = 0; iy < raster.height; ++iy) {
    for (int ix = 0; ix < raster.width; ++ix) {
      if (raster.at(ix, iy) != localizer::kOccupied) continue;
      bool seen = false;
      for (const Eigen::Vector2i& step : steps) {
        const Eigen::Vector2i n = Eigen::Vector2i(ix, iy) + step;
        if (!free_cell(raster, n)) continue;
        for (std::size_t k = 0; k < drive.poses.size(); k += 2) {  // every 0.5 m is enough to see
          const Pose2 T_map_laser = drive.poses[k] * drive.lidar_def.T_base_laser;
          const Eigen::Vector2d d = raster.center_of(n.x(), n.y()) - T_map_laser.translation();
          const double bearing = localizer::wrap_angle(std::atan2(d.y(), d.x()) - T_map_laser.theta);
          if (d.norm() > drive.lidar_def.range_max_m || std::abs(bearing) > 0.5 * drive.lidar_def.fov_rad) continue;
          if (line_free(raster, raster.cell_of(T_map_laser.translation()), n)) {
            seen = true;
            break;
          }
        }
        if (seen) break;
      }
      if (seen) faces.push_back({ix, iy});
    }
  }
  return faces;
}

// Of the raster cells `cells`, the fraction whose map cell is occupied (the grids share cell centres).
double fraction_occupied(const std::vector<Eigen::Vector2i>& cells, const OccupancyGrid& raster,
                         const OccupancyGrid& map) {
  int kept = 0;
  for (const Eigen::Vector2i& c : cells) {
    const Eigen::Vector2i m = map.cell_of(raster.center_of(c.x(), c.y()));
    kept += map.inside(m.x(), m.y()) && map.at(m.x(), m.y()) == localizer::kOccupied;
  }
  return double(kept) / double(cells.size());
}

// Of the map's occupied cells, the fraction with an occupied raster cell in their 3 x 3 block.
double fraction_near_raster(const OccupancyGrid& map, const OccupancyGrid& raster) {
  int occupied = 0, near = 0;
  for (int iy = 0; iy < map.height; ++iy) {
    for (int ix = 0; ix < map.width; ++ix) {
      if (map.at(ix, iy) != localizer::kOccupied) continue;
      ++occupied;
      const Eigen::Vector2i r = raster.cell_of(map.center_of(ix, iy));
      bool hit = false;
      for (int dy = -1; dy <= 1 && !hit; ++dy) {
        for (int dx = -1; dx <= 1 && !hit; ++dx) {
          hit = raster.inside(r.x() + dx, r.y() + dy) && raster.at(r.x() + dx, r.y() + dy) == localizer::kOccupied;
        }
      }
      near += hit;
    }
  }
  return double(near) / double(occupied);
}

// The drives of the corridor tests: along the paper's corridor to its far end and back to the
// middle, mapped at poses with 0.01 m and 0.2 deg of noise (the corrected keyframe poses of a real
// log are not exact either), with the walls on the cell centres, a quarter and half a cell off.
//
// A cell's last updates decide it. Heading +x, a wall cell is crossed by grazing rays while the
// robot approaches and hit last, as it passes; behind the robot it is out of view. On the way
// back the first half's walls are ahead again, and as the robot stops at the middle only grazing
// rays reach them. Off the cell centres, a grazing ray crosses the row of the face cells for up to
// a whole cell across before it ends, and pose noise moves its end in and out of the wall.
std::vector<DriveDef> corridor_drives() {
  std::vector<DriveDef> drives;
  for (const double shift_y_m : {0.0, 0.0125, 0.024}) {
    drives.push_back({"worlds/corridor70.yaml", 35.0, shift_y_m, 0.01, localizer::deg_to_rad(0.2)});
  }
  return drives;
}

}  // namespace

TEST_CASE("a miss does not clear a cell that a beam of the same scan ends in", "[mapping]") {
  // Beam 0 ends at x = 1.0; beam 1, on the same bearing, runs on through that cell to x = 2.0.
  const std::vector<localizer::LaserScan> scans = {beams_along_x({1.0f, 2.0f})};
  CHECK(value_at(map_of(scans), 1.0, 0.0) == localizer::kOccupied);
  // Beam by beam (the legacy insertion) the hit and the miss cancel to unknown.
  CHECK(value_at(map_of(scans, mapping::legacy_log_odds()), 1.0, 0.0) == localizer::kUnknown);
}

TEST_CASE("a ray stops one cell short of its end cell, and three misses make a cell free", "[mapping]") {
  const std::vector<localizer::LaserScan> scans(3, beams_along_x({1.0f}));
  const OccupancyGrid grid = map_of(scans);
  CHECK(value_at(grid, 1.0, 0.0) == localizer::kOccupied);
  // The guard cell is never updated; the one before it has 3 x -0.2 < -0.5, from one scan only -0.2.
  CHECK(value_at(grid, 0.95, 0.0) == localizer::kUnknown);
  CHECK(value_at(grid, 0.9, 0.0) == localizer::kFree);
  CHECK(value_at(map_of({beams_along_x({1.0f})}), 0.9, 0.0) == localizer::kUnknown);
}

TEST_CASE("a no-return clears up to the sensor's range, end cell included, and no further", "[mapping]") {
  const std::vector<localizer::LaserScan> scans(3, beams_along_x({2.0f}, 2.0));
  const OccupancyGrid grid = map_of(scans);
  CHECK(value_at(grid, 1.5, 0.0) == localizer::kFree);
  CHECK(value_at(grid, 2.0, 0.0) == localizer::kFree);
  CHECK(value_at(grid, 2.1, 0.0) == localizer::kUnknown);
}

TEST_CASE("a 70 m corridor mapped from a drive along it and half back keeps at least 95 % of its seen wall-face cells",
          "[mapping][corridor][slow]") {
  double worst_legacy = 1.0;
  for (const DriveDef& def : corridor_drives()) {
    const CorridorDrive drive(def);
    const OccupancyGrid raster = mapping::rasterize(drive.world.geometry, 0.05);
    const std::vector<Eigen::Vector2i> faces = seen_wall_faces(drive, raster);
    const double kept = fraction_occupied(faces, raster, drive.map({}));
    const double kept_legacy = fraction_occupied(faces, raster, drive.map(mapping::legacy_log_odds()));
    INFO("walls shifted " << def.shift_y_m << " m: " << faces.size() << " seen wall-face cells, kept " << kept
                          << ", legacy " << kept_legacy);
    REQUIRE(faces.size() > 2 * 1300);  // both long faces, most of their 1400 cells each
    CHECK(kept >= 0.95);
    worst_legacy = std::min(worst_legacy, kept_legacy);
  }
  CHECK(worst_legacy < 0.95);  // the earlier rules (legacy_log_odds) carve them
}

TEST_CASE(
    "of the corridor map's occupied cells, at least 95 % lie within one cell of the world raster's occupied cells",
    "[mapping][corridor]") {
  for (const DriveDef& def : corridor_drives()) {
    const CorridorDrive drive(def);
    const double near = fraction_near_raster(drive.map({}), mapping::rasterize(drive.world.geometry, 0.05));
    INFO("walls shifted " << def.shift_y_m << " m: " << near);
    CHECK(near >= 0.95);
  }
}

TEST_CASE("maps from scans are deterministic", "[mapping]") {
  const DriveDef def = corridor_drives().back();
  CHECK(CorridorDrive(def).map({}).cells == CorridorDrive(def).map({}).cells);
}
