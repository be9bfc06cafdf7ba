#include "harness/simulate/scenario_disturbances.h"

#include <cstdio>

#include "localizer/pose2.h"
#include "sim/world_limits.h"
#include "sim/world_loader.h"

namespace hallway::harness {

using config::YamlMap;
using localizer::deg_to_rad;

WorldExtent::WorldExtent(const sim::WorldDef& world) : b(localizer::bounds_of(world.geometry)) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%.2f, %.2f] x [%.2f, %.2f] m", b.min.x(), b.max.x(), b.min.y(), b.max.y());
  text = buf;
}

bool WorldExtent::contains(const Eigen::Vector2d& p) const {
  return b.empty || ((p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all());
}

namespace {

// The index (1-based) of the first shape of g that overlaps the box p ± half, 0 when none does.
std::size_t overlapping_shape(const localizer::Geometry& g, const Eigen::Vector2d& p, double half_m) {
  const Eigen::Vector2d half(half_m, half_m);
  for (std::size_t i = 0; i < g.polygons.size(); ++i)
    if (localizer::overlaps_box(g.polygons[i], p - half, p + half)) return i + 1;
  for (std::size_t i = 0; i < g.circles.size(); ++i)
    if (localizer::overlaps_box(g.circles[i], p - half, p + half)) return g.polygons.size() + i + 1;
  return 0;
}

}  // namespace

void check_body_position(YamlMap& y, const std::string& key, const Eigen::Vector2d& p, const sim::WorldDef& world,
                         const WorldExtent& extent, double half_m, const localizer::Geometry* clutter) {
  if (!extent.contains(p)) y.fail(key, "outside the world's extent " + extent.text);
  if (overlapping_shape(world.geometry, p, half_m) != 0) y.fail(key, "inside an obstacle of the world");
  if (clutter && overlapping_shape(*clutter, p, half_m) != 0) y.fail(key, "inside the scenario's clutter");
}

namespace {

sim::TimeWindow read_window(YamlMap& y) {
  sim::TimeWindow w;
  w.at_s = y.required_number("at_s");
  w.duration_s = y.required_number("duration_s");
  return w;
}

void read_people(YamlMap& y, Scenario& sc, const WorldExtent& extent) {
  for (auto& p : y.maps("people")) {
    sim::Pedestrian person;
    person.radius_m = p.number("radius_m", person.radius_m);
    // A person starts and turns clear of every obstacle and of the robot (Box2D would throw
    // whatever overlaps out of the way: the robot's odometry would then lie by the push).
    person.from = p.vec2("from");
    check_body_position(p, "from", person.from, sc.world, extent, person.radius_m, &sc.sim.clutter);
    if ((person.from - sc.sim.start.translation()).norm() < person.radius_m + sc.sim.robot.body_radius_m)
      p.fail("from", "on the robot at its start");
    person.to = p.vec2("to");
    check_body_position(p, "to", person.to, sc.world, extent, person.radius_m, &sc.sim.clutter);
    if ((person.to - sc.sim.start.translation()).norm() < person.radius_m + sc.sim.robot.body_radius_m)
      p.fail("to", "on the robot at its start");
    // Where the person stands (at either end) is no place to put the kidnapped robot.
    for (std::size_t k = 0; k < sc.sim.kidnaps.size(); ++k)
      for (const Eigen::Vector2d& at : {person.from, person.to})
        if ((at - sc.sim.kidnaps[k].pose.translation()).norm() < person.radius_m + sc.sim.robot.body_radius_m)
          p.fail(at == person.from ? "from" : "to", "where kidnap " + std::to_string(k + 1) + " puts the robot");
    if ((person.to - person.from).norm() < 0.1) p.fail("to", "a walk must be at least 0.1 m long");
    person.speed_mps = p.number("speed_mps", person.speed_mps);
    person.start_s = p.number("start_s", person.start_s);
    person.pause_s = p.number("pause_s", person.pause_s);
    p.finish();
    sc.sim.people.push_back(person);
  }
}

void read_faults(YamlMap y, sim::Faults& f) {
  for (auto& w : y.maps("lidar_blind")) {
    f.lidar_blind.push_back(read_window(w));
    w.finish();
  }
  for (auto& d : y.maps("dust")) {
    sim::DustBurst b;
    b.window = read_window(d);
    b.fraction = d.number("fraction", b.fraction);
    b.max_range_m = d.number("max_range_m", b.max_range_m);
    d.finish();
    f.dust.push_back(b);
  }
  for (auto& s : y.maps("wheel_slip")) {
    sim::WheelSlip w;
    w.window = read_window(s);
    w.slip = s.number("slip", w.slip);
    s.finish();
    f.wheel_slip.push_back(w);
  }
  for (auto& p : y.maps("push")) {
    sim::Push push;
    push.window = read_window(p);
    push.v_mps = p.number("v_mps", push.v_mps);
    push.w_rad_s = p.degrees("w_deg_s", push.w_rad_s);
    p.finish();
    f.push.push_back(push);
  }
  for (auto& o : y.maps("odometry_lie")) {
    sim::OdometryLie lie;
    lie.window = read_window(o);
    lie.mode =
        o.choice("mode", "reverse") == "freeze" ? sim::OdometryLie::Mode::kFreeze : sim::OdometryLie::Mode::kReverse;
    o.finish();
    f.odometry_lie.push_back(lie);
  }
  for (auto& j : y.maps("odometry_jump")) {
    sim::OdometryJump jump;
    jump.at_s = j.required_number("at_s");
    const auto step = j.numbers("step", 3);
    if (std::abs(step[0]) > 100.0 || std::abs(step[1]) > 100.0 || std::abs(step[2]) > 180.0)
      j.fail("step", "expected |dx|, |dy| <= 100 m and |dtheta| <= 180 deg");
    jump.step = {step[0], step[1], deg_to_rad(step[2])};
    j.finish();
    f.odometry_jump.push_back(jump);
  }
  // The replay fault of the same name (hallway replay --beam-dropout).
  f.beam_dropout = y.number("beam_dropout", f.beam_dropout);
  y.finish();
}

void read_mapping_drive(YamlMap y, Scenario& sc, const WorldExtent& extent) {
  if (y.choice("source") == "world") {
    y.finish();
    return;
  }
  sim::MappingDrive d;
  d.start = sc.sim.start;
  if (y.present("start")) {
    d.start = y.pose("start", sim::kMaxExtent);
    check_body_position(y, "start", d.start.translation(), sc.world, extent, sc.sim.robot.body_radius_m);
  }
  d.waypoints = sc.sim.waypoints;
  if (const YAML::Node w = y.node("waypoints")) {
    if (!w.IsSequence() || w.size() == 0) y.fail("waypoints", "expected a list of [x, y] points");
    d.waypoints.clear();
    for (const auto& p : w) {
      const auto v = config::read_numbers(y, p, "waypoints", 2);
      d.waypoints.emplace_back(v[0], v[1]);
      if (!extent.contains(d.waypoints.back()))
        y.fail("waypoints", "a waypoint is outside the world's extent " + extent.text);
    }
  }
  if (d.waypoints.empty()) y.fail("waypoints", "the mapping drive needs waypoints (the route has none)");
  d.speed_mps = y.number("speed_mps", d.speed_mps, 0.0, sc.sim.robot.max_speed_mps, true);
  d.seed = std::uint64_t(y.integer("seed", int(d.seed)));
  d.scan_spacing_m = y.number("scan_spacing_m", d.scan_spacing_m);
  d.translation_sigma_m = y.number("translation_sigma_m", d.translation_sigma_m);
  d.rotation_sigma_rad = y.degrees("rotation_sigma_deg", d.rotation_sigma_rad);
  d.correlation_m = y.number("correlation_m", d.correlation_m);
  y.finish();
  sc.mapping_drive = d;
}

}  // namespace

void read_disturbances(YamlMap& y, Scenario& sc, const WorldExtent& extent) {
  if (auto m = y.optional_map("clutter")) {
    sim::read_primitives(*m, sc.sim.clutter);
    m->finish();
    // Clutter is static: on the robot's start or a kidnap pose, Box2D would push the robot out.
    const double robot = sc.sim.robot.body_radius_m;
    if (const std::size_t i = overlapping_shape(sc.sim.clutter, sc.sim.start.translation(), robot))
      y.fail("clutter", "shape " + std::to_string(i) + " lies on the robot at its start");
    for (std::size_t k = 0; k < sc.sim.kidnaps.size(); ++k)
      if (const std::size_t i = overlapping_shape(sc.sim.clutter, sc.sim.kidnaps[k].pose.translation(), robot))
        y.fail("clutter", "shape " + std::to_string(i) + " lies on the robot at kidnap " + std::to_string(k + 1));
  }
  read_people(y, sc, extent);
  if (auto m = y.optional_map("faults")) read_faults(*m, sc.sim.faults);
  if (auto m = y.optional_map("map")) read_mapping_drive(*m, sc, extent);
}

localizer::OccupancyGrid scenario_map(const Scenario& scenario) {
  if (scenario.mapping_drive)
    return sim::map_from_mapping_drive(scenario.world, scenario.sim, *scenario.mapping_drive,
                                       scenario.map_resolution_m);
  return sim::world_map(scenario.world, scenario.map_resolution_m);
}

}  // namespace hallway::harness
