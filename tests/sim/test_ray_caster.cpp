// The lidar's ray caster (sim/ray_caster.h) against Box2D's own b2World::RayCast, which it
// replaces: the same hits, to float precision, in a primitive world, a map_server world and a
// world with a walking person and the robot.
#include <box2d/box2d.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "localizer/pose2.h"
#include "sim/disturbances.h"
#include "sim/kobuki.h"
#include "sim/ray_caster.h"
#include "sim/simulation.h"
#include "sim/world_loader.h"
#include "test_support.h"

using namespace hallway;

namespace {

// Box2D's closest hit of any fixture but the robot's: what the lidar cast before RayCaster.
class ClosestHit final : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2& normal, float fraction) override {
    if (fixture->GetFilterData().categoryBits & sim::kRobotCategory) return -1.0f;
    fraction_ = fraction;
    normal_ = normal;
    return fraction;
  }
  float fraction_ = -1.0f;
  b2Vec2 normal_{0.0f, 0.0f};
};

double box2d_cast(const b2World& world, const Eigen::Vector2d& from, const Eigen::Vector2d& d, double max_m,
                  Eigen::Vector2d* normal) {
  const b2Vec2 p1(float(from.x()), float(from.y()));
  const b2Vec2 p2(float(from.x() + max_m * d.x()), float(from.y() + max_m * d.y()));
  ClosestHit hit;
  world.RayCast(&hit, p1, p2);
  if (hit.fraction_ < 0.0f) return -1.0;
  *normal = Eigen::Vector2d(double(hit.normal_.x), double(hit.normal_.y));
  const double dx = double(p2.x) - double(p1.x), dy = double(p2.y) - double(p1.y);
  return double(hit.fraction_) * std::sqrt(dx * dx + dy * dy);
}

struct Agreement {
  int rays = 0, hits = 0, apart = 0;  // apart: hit in one and not the other, or farther than float allows
  double worst_m = 0.0;
};

// Casts rays from random points of [lo, hi] in random directions with both casters.
Agreement compare(const b2World& world, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int rays, double max_m) {
  sim::RayCaster caster(world);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), ua(-localizer::kPi, localizer::kPi);
  Agreement a;
  for (int i = 0; i < rays; ++i) {
    const Eigen::Vector2d from(ux(rng), uy(rng));
    const double angle = ua(rng);
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    Eigen::Vector2d n_box2d(0.0, 0.0), n_ours(0.0, 0.0);
    const double t_box2d = box2d_cast(world, from, d, max_m, &n_box2d);
    const double t_ours = caster.cast(from, d, max_m, &n_ours);
    ++a.rays;
    if (t_box2d < 0.0 && t_ours < 0.0) continue;
    if (t_box2d >= 0.0 && t_ours >= 0.0) {
      ++a.hits;
      a.worst_m = std::max(a.worst_m, std::abs(t_box2d - t_ours));
      // Box2D's float end points turn the ray by ~1e-7 rad, which moves a hit on a surface the
      // ray grazes by that much over the cosine of the incidence.
      const double tolerance_m = 1e-4 / std::max(std::abs(d.dot(n_box2d)), 1e-2);
      if (std::abs(t_box2d - t_ours) <= tolerance_m && n_box2d.dot(n_ours) > 0.999) continue;
    }
    ++a.apart;
  }
  return a;
}

}  // namespace

// The corridor's polygons. Its cylinders are left out: Box2D's circle cast loses up to 1.3 mm at
// 25 m in float (it squares the ray's 25 m length), where RayCaster's is exact in double (the test
// below checks it against the analytic distance).
TEST_CASE("the ray caster finds Box2D's hits in the flagship corridor", "[sim][lidar][ray_caster]") {
  sim::WorldDef w = sim::load_world(test::source_path("worlds/corridor70.yaml"));
  w.geometry.circles.clear();
  b2World world(b2Vec2(0.0f, 0.0f));
  sim::add_static_geometry(world, w.geometry);
  const Agreement a = compare(world, {0.0, -1.0}, {70.0, 1.0}, 50000, 25.0);
  INFO(a.hits << " hits of " << a.rays << " rays, " << a.apart << " apart, worst " << a.worst_m << " m");
  CHECK(a.hits > 40000);
  CHECK(a.apart == 0);
  CHECK(a.worst_m < 1e-2);
}

TEST_CASE("the ray caster finds Box2D's hits in a map_server world of cell boxes", "[sim][lidar][ray_caster]") {
  const sim::WorldDef w = sim::load_world(test::source_path("worlds/office_loop_map.yaml"));
  REQUIRE(w.grid.has_value());
  b2World world(b2Vec2(0.0f, 0.0f));
  sim::add_static_geometry(world, w.geometry);
  const Eigen::Vector2d lo = w.grid->origin_m;
  const Eigen::Vector2d hi = lo + w.grid->resolution_m * Eigen::Vector2d(w.grid->width, w.grid->height);
  const Agreement a = compare(world, lo, hi, 50000, 30.0);
  INFO(a.hits << " hits of " << a.rays << " rays, " << a.apart << " apart, worst " << a.worst_m << " m");
  CHECK(a.hits > 40000);
  CHECK(a.apart == 0);
  CHECK(a.worst_m < 1e-2);
}

TEST_CASE("the ray caster sees circles and people, never the robot, and not a shape it starts in",
          "[sim][lidar][ray_caster]") {
  b2World world(b2Vec2(0.0f, 0.0f));
  localizer::Geometry g;
  g.polygons.push_back(localizer::make_box({5.0, 0.0}, {0.2, 10.0}, 0.0));  // a wall, face at x = 4.9
  g.circles.push_back({{2.0, 2.0}, 0.3});
  sim::add_static_geometry(world, g);
  sim::Pedestrian person;
  person.from = {3.0, -2.0};
  person.to = {4.0, -2.0};
  sim::Crowd crowd(world, {person});
  sim::Kobuki robot(world, sim::KobukiDef{}, {0.0, 0.0, 0.0});
  sim::RayCaster caster(world);
  Eigen::Vector2d n(0.0, 0.0);
  // Ahead: the wall, through the robot's own body.
  CHECK(caster.cast({0.0, 0.0}, {1.0, 0.0}, 20.0, &n) == Approx(4.9).margin(1e-6));
  CHECK(n.x() == Approx(-1.0));
  // The cylinder, its normal pointing back at the ray.
  const Eigen::Vector2d to_circle = Eigen::Vector2d(2.0, 2.0).normalized();
  CHECK(caster.cast({0.0, 0.0}, to_circle, 20.0, &n) == Approx(std::sqrt(8.0) - 0.3).margin(1e-6));
  CHECK(n.dot(to_circle) == Approx(-1.0));
  // The person (a moving body, cast by Box2D): a circle of radius_m about (3, -2).
  const Eigen::Vector2d to_person = Eigen::Vector2d(3.0, -2.0).normalized();
  CHECK(caster.cast({0.0, 0.0}, to_person, 20.0, &n) == Approx(std::sqrt(13.0) - person.radius_m).margin(1e-5));
  // From inside the wall's box nothing of it is seen; beyond it there is nothing.
  CHECK(caster.cast({5.0, 0.0}, {1.0, 0.0}, 20.0) < 0.0);
  // Within max_m only.
  CHECK(caster.cast({0.0, 0.0}, {1.0, 0.0}, 4.0) < 0.0);
}
