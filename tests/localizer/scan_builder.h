// Worlds, maps and LMS111 scans for the localizer's own tests, without the simulator: the unit
// under test (hallway::localizer) links alone, so its tests take no scan from Box2D (sim/lidar.h)
// and no map from mapping/.
// - Worlds are plain data drawn in code: walls (a face from → to, the body on one side, door
//   openings and recesses), boxes and cylinders, built into convex polygons and circles the way
//   sim::add_wall and sim::load_world build them. corridor70, corridor70_bare and office_loop are
//   worlds/*.yaml written out here.
// - The map is mapping::rasterize's: a cell is occupied when its square overlaps a shape.
// - A beam is an exact intersection of the ray with the shapes' edges (entered from outside, as
//   Box2D counts a polygon) and circles; the beam layout, range limits, noise and the order of the
//   noise draws are sim::LidarDef's defaults and sim::Lidar::scan's, so a Bench's scans are the
//   simulator's to float precision (tests/sim/test_localizer_sim.cpp checks both against the simulator).
#pragma once

#include <algorithm>
#include <boost/random/normal_distribution.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "localizer/geometry.h"
#include "localizer/laser_scan.h"
#include "localizer/likelihood_field.h"
#include "localizer/occupancy_grid.h"
#include "localizer/pose2.h"

namespace hallway::test::scans {

using localizer::Geometry;
using Vec2 = Eigen::Vector2d;

// A door in a wall, measured along the wall from its start.
struct Opening {
  double at_m = 0.0;  // centre
  double width_m = 0.9;
  double recess_m = 0.0;  // > 0: a closed door (leaf 0.05 m thick) set back this far; 0: open
};

enum class Side { kCenter, kLeft, kRight };  // where the body lies, walking from → to

struct Wall {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
  double thickness_m = 0.2;
  Side side = Side::kCenter;
  std::vector<Opening> openings = {};
};

struct Box {
  Vec2 center = Vec2::Zero();
  Vec2 size = Vec2::Zero();
  double yaw_deg = 0.0;
};

struct World {
  std::vector<Wall> walls = {};
  std::vector<Box> boxes = {};
  std::vector<localizer::Circle> cylinders = {};
};

inline Wall wall(const Vec2& from, const Vec2& to, Side side = Side::kCenter, double thickness_m = 0.2,
                 std::vector<Opening> openings = {}) {
  return Wall{from, to, thickness_m, side, std::move(openings)};
}

// The wall's boxes: the pieces between openings, door leaves and the jambs of recesses deeper than
// the wall (sim::add_wall).
inline void add_wall(const Wall& w, Geometry& g) {
  const Vec2 d = w.to - w.from;
  const double length = d.norm();
  if (length <= 0.0) return;
  const Vec2 u = d / length, left(-u.y(), u.x());
  const Vec2 back = w.side == Side::kLeft ? left : w.side == Side::kRight ? Vec2(-left) : Vec2::Zero();
  const double yaw = std::atan2(u.y(), u.x()), t = w.thickness_m, leaf = 0.05;
  auto piece = [&](double s0, double s1, double n0, double n1) {
    if (s1 - s0 <= 1e-9 || n1 - n0 <= 1e-9) return;
    const Vec2 c = w.from + u * (0.5 * (s0 + s1)) +
                   (w.side == Side::kCenter ? left * (0.5 * (n0 + n1) - 0.5 * t) : back * (0.5 * (n0 + n1)));
    g.polygons.push_back(localizer::make_box(c, {s1 - s0, n1 - n0}, yaw));
  };
  std::vector<Opening> sorted = w.openings;
  std::sort(sorted.begin(), sorted.end(), [](const Opening& a, const Opening& b) { return a.at_m < b.at_m; });
  double s = 0.0;
  for (const Opening& o : sorted) {
    const double a = o.at_m - 0.5 * o.width_m, b = o.at_m + 0.5 * o.width_m;
    piece(s, a, 0.0, t);
    if (o.recess_m > 0.0) {
      piece(a, b, o.recess_m, o.recess_m + leaf);
      if (o.recess_m > t) {
        piece(a - 0.05, a, t, o.recess_m + leaf);
        piece(b, b + 0.05, t, o.recess_m + leaf);
      }
    }
    s = b;
  }
  piece(s, length, 0.0, t);
}

// Walls, then boxes as polygons; cylinders as circles (sim::read_primitives' order).
inline Geometry build(const World& world) {
  Geometry g;
  for (const Wall& w : world.walls) add_wall(w, g);
  for (const Box& b : world.boxes)
    g.polygons.push_back(localizer::make_box(b.center, b.size, localizer::deg_to_rad(b.yaw_deg)));
  g.circles = world.cylinders;
  return g;
}

// worlds/corridor70_bare.yaml: 70 m along x, wall faces at y = ±1 and x = 0, 70.
inline World corridor70_bare() {
  return World{{wall({0.0, -1.0}, {70.0, -1.0}, Side::kRight), wall({0.0, 1.0}, {70.0, 1.0}, Side::kLeft),
                wall({0.0, -1.2}, {0.0, 1.2}, Side::kLeft), wall({70.0, -1.2}, {70.0, 1.2}, Side::kRight)},
               {},
               {}};
}

// worlds/corridor70.yaml: the bare corridor with doors, three open doorways into rooms, fire
// extinguishers, hose cabinets and furniture.
inline World corridor70() {
  World w = corridor70_bare();
  w.walls[0].openings = {{4.3, 0.9, 0.12},  {11.8, 0.9, 0.15}, {19.5, 0.9, 0.0}, {26.1, 1.2, 0.15},
                         {37.4, 0.9, 0.12}, {45.9, 0.9, 0.18}, {58.2, 0.9, 0.0}, {64.7, 0.9, 0.12}};
  w.walls[1].openings = {{7.6, 0.9, 0.15},  {15.2, 0.9, 0.12}, {23.9, 0.9, 0.15}, {31.0, 0.9, 0.0},
                         {41.3, 1.2, 0.18}, {50.6, 0.9, 0.12}, {55.1, 0.9, 0.15}, {67.0, 0.9, 0.12}};
  for (const auto& [a, b] : std::vector<std::pair<Vec2, Vec2>>{{{18.0, -1.1}, {18.0, -4.3}},
                                                               {{21.5, -1.1}, {21.5, -4.3}},
                                                               {{17.9, -4.2}, {21.6, -4.2}},
                                                               {{56.5, -1.1}, {56.5, -4.6}},
                                                               {{60.4, -1.1}, {60.4, -4.6}},
                                                               {{56.4, -4.5}, {60.5, -4.5}},
                                                               {{29.2, 1.1}, {29.2, 4.5}},
                                                               {{33.4, 1.1}, {33.4, 4.5}},
                                                               {{29.1, 4.4}, {33.5, 4.4}}})
    w.walls.push_back(wall(a, b));
  for (const double x : {2.6, 17.3, 33.8, 52.4}) w.cylinders.push_back({{x, -0.90}, 0.09});
  for (const double x : {9.9, 28.4, 47.7, 61.5}) w.cylinders.push_back({{x, 0.90}, 0.09});
  w.boxes = {{{40.2, -0.90}, {0.7, 0.2}, 0.0}, {{20.8, 0.90}, {0.7, 0.2}, 0.0}, {{62.9, -0.90}, {0.7, 0.2}, 0.0},
             {{20.2, -3.4}, {1.2, 0.6}, 0.0},  {{58.0, -3.9}, {0.8, 0.8}, 0.0}, {{32.2, 3.6}, {1.0, 0.5}, 0.0}};
  return w;
}

// worlds/office_loop.yaml: a 40 m x 30 m loop of 2 m corridors (centre lines y = 2, x = 38, y = 28,
// x = 2) around a block of rooms.
inline World office_loop() {
  const Side L = Side::kLeft, R = Side::kRight;
  World w;
  w.walls = {
      wall({0.8, 1.0}, {39.2, 1.0}, R, 0.2, {{27.2, 0.9, 0.15}}),
      wall({0.8, 29.0}, {39.2, 29.0}, L, 0.2, {{14.2, 0.9, 0.15}}),
      wall({1.0, 0.8}, {1.0, 29.2}, L),
      wall({39.0, 0.8}, {39.0, 29.2}, R, 0.2, {{7.2, 1.2, 0.18}}),
      wall({3.0, 3.0}, {37.0, 3.0}, L, 0.2,
           {{2.5, 0.9, 0.0}, {7.5, 0.9, 0.0}, {12.5, 0.9, 0.0}, {21.0, 0.9, 0.15}, {28.0, 0.9, 0.15}}),
      wall({3.0, 27.0}, {37.0, 27.0}, R, 0.2, {{7.0, 0.9, 0.15}, {21.5, 0.9, 0.0}, {26.5, 0.9, 0.0}, {31.5, 0.9, 0.0}}),
      wall({3.0, 3.0}, {3.0, 27.0}, R),
      wall({37.0, 3.0}, {37.0, 27.0}, L, 0.2, {{9.0, 0.9, 0.15}, {17.0, 0.9, 0.15}})};
  for (const double x : {8.0, 13.0, 18.0}) w.walls.push_back(wall({x, 3.1}, {x, 7.1}, Side::kCenter, 0.15));
  w.walls.push_back(wall({3.1, 7.0}, {18.1, 7.0}, Side::kCenter, 0.15));
  for (const double x : {22.0, 27.0, 32.0}) w.walls.push_back(wall({x, 22.9}, {x, 26.9}, Side::kCenter, 0.15));
  w.walls.push_back(wall({21.9, 23.0}, {36.9, 23.0}, Side::kCenter, 0.15));
  w.boxes = {{{5.5, 5.5}, {0.8, 0.6}, 0.0},   {{10.5, 5.2}, {1.2, 0.6}, 15.0},  {{15.5, 5.7}, {0.6, 0.6}, 0.0},
             {{24.5, 24.8}, {1.0, 0.6}, 0.0}, {{29.5, 24.3}, {0.7, 0.7}, 30.0}, {{34.5, 24.6}, {1.2, 0.5}, 0.0},
             {{1.2, 14.0}, {0.4, 1.0}, 0.0}};
  w.cylinders = {{{3.12, 20.0}, 0.09}, {{38.88, 22.0}, 0.09}};
  return w;
}

inline World world_named(const std::string& name) {
  if (name == "corridor70") return corridor70();
  if (name == "corridor70_bare") return corridor70_bare();
  if (name == "office_loop") return office_loop();
  throw std::invalid_argument("scan_builder: no world named " + name);
}

// Every cell whose square overlaps a shape (positive area) occupied, all else free (mapping::rasterize).
inline localizer::OccupancyGrid rasterize(const Geometry& g, double resolution_m, double margin_m = 1.0) {
  const localizer::Bounds all = localizer::bounds_of(g);
  localizer::OccupancyGrid grid = localizer::make_grid(all.min, all.max, resolution_m, margin_m);
  auto mark = [&grid](const auto& shape, const localizer::Bounds& box) {
    const Eigen::Vector2i c0 = grid.cell_of(box.min), c1 = grid.cell_of(box.max);
    for (int iy = std::max(0, c0.y()); iy <= std::min(grid.height - 1, c1.y()); ++iy)
      for (int ix = std::max(0, c0.x()); ix <= std::min(grid.width - 1, c1.x()); ++ix) {
        const Vec2 lo = grid.origin_m + grid.resolution_m * Vec2(ix, iy);
        if (localizer::overlaps_box(shape, lo, lo + Vec2::Constant(grid.resolution_m)))
          grid.at(ix, iy) = localizer::kOccupied;
      }
  };
  for (const auto& poly : g.polygons) mark(poly, localizer::bounds_of(Geometry{{poly}, {}}));
  for (const auto& circle : g.circles) mark(circle, localizer::bounds_of(Geometry{{}, {circle}}));
  return grid;
}

// Distance from p along the unit direction d to the first shape it enters, or -1 beyond max_m. A
// polygon counts where the ray crosses an edge from outside (a ray starting inside one misses it,
// as in Box2D), a circle where the ray enters it.
inline double cast_ray(const Geometry& g, const Vec2& p, double angle_rad, double max_m) {
  const Vec2 d(std::cos(angle_rad), std::sin(angle_rad));
  double best = std::numeric_limits<double>::infinity();
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (const auto& poly : g.polygons) {
    const auto& v = poly.vertices;
    double area = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) area += cross(v[i], v[(i + 1) % v.size()]);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 e = v[(i + 1) % v.size()] - v[i], w = v[i] - p;
      const double den = cross(d, e);  // < 0: entering a counter-clockwise polygon
      if (!(area > 0.0 ? den < 0.0 : den > 0.0)) continue;
      const double t = cross(w, e) / den, s = cross(w, d) / den;
      if (t >= 0.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
    }
  }
  for (const auto& c : g.circles) {
    const Vec2 m = p - c.center;
    const double b = m.dot(d), disc = b * b - (m.squaredNorm() - c.radius_m * c.radius_m);
    if (disc < 0.0) continue;
    const double t = -b - std::sqrt(disc);
    if (t >= 0.0) best = std::min(best, t);
  }
  return best <= max_m ? best : -1.0;
}

// The SICK LMS111 as the simulator's lidar has it by default (sim::LidarDef).
struct Lms111 {
  int beams = 541;                                                   // 270 deg in 0.5 deg steps
  double angle_min_rad = -0.5 * localizer::deg_to_rad(270.0);        // -fov / 2
  double angle_increment_rad = localizer::deg_to_rad(0.5);           // LidarDef::resolution_rad
  double range_min_m = 0.5;                                          // readings below are no-returns too
  double range_max_m = 20.0;                                         // no-returns read this
  double range_sigma_m = 0.012;                                      // ε_ρ (eq 6); 0: exact ranges
  double bearing_sigma_rad = localizer::deg_to_rad(0.01);            // ε_β (eq 6); 0: exact bearings
  localizer::Pose2 T_base_laser = localizer::Pose2{0.10, 0.0, 0.0};  // 10 cm ahead of the base
};

// One scan at T_world_base (sim::Lidar::scan without the systematic bias): the beam leaves at
// β_i + ε_β, the range is the hit + ε_ρ, and a reading outside [range_min, range_max) is range_max.
inline localizer::LaserScan lms111_scan(const Geometry& g, const localizer::Pose2& T_world_base, const Lms111& def,
                                        std::mt19937_64& rng) {
  localizer::LaserScan s;
  s.angle_min_rad = def.angle_min_rad;
  s.angle_increment_rad = def.angle_increment_rad;
  s.range_min_m = def.range_min_m;
  s.range_max_m = def.range_max_m;
  s.T_base_laser = def.T_base_laser;
  const localizer::Pose2 T_world_laser = T_world_base * def.T_base_laser;
  s.ranges_m.resize(std::size_t(def.beams));
  boost::random::normal_distribution<double> n01(0.0, 1.0);               // the simulator's generator
  const double cast_m = def.range_max_m + 5.0 * def.range_sigma_m + 0.1;  // noise may push a far hit either way
  for (int i = 0; i < def.beams; ++i) {
    const double bearing = s.angle_min_rad + i * def.angle_increment_rad;
    const double e_beta = def.bearing_sigma_rad * n01(rng);
    const double e_rho = def.range_sigma_m * n01(rng);
    const double hit = cast_ray(g, T_world_laser.translation(), T_world_laser.theta + bearing + e_beta, cast_m);
    double r = hit < 0.0 ? def.range_max_m : hit + e_rho;
    if (r < def.range_min_m || r >= def.range_max_m) r = def.range_max_m;
    s.ranges_m[std::size_t(i)] = float(r);
  }
  return s;
}

// A world with its 0.05 m map, the default likelihood field and a noisy LMS111 (seed 11, as
// tests/test_world.h's simulator bench).
struct Bench {
  Geometry world;
  localizer::OccupancyGrid grid;
  localizer::LikelihoodField field;
  Lms111 lidar;
  std::mt19937_64 rng{11};

  explicit Bench(const World& w, const Lms111& def = {})
      : world(build(w)), grid(rasterize(world, 0.05)), field(localizer::make_likelihood_field(grid, {})), lidar(def) {}
  explicit Bench(const std::string& name, const Lms111& def = {}) : Bench(world_named(name), def) {}
  localizer::LaserScan scan(const localizer::Pose2& pose) { return lms111_scan(world, pose, lidar, rng); }
};

}  // namespace hallway::test::scans
