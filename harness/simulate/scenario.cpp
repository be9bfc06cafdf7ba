#include "harness/simulate/scenario.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "config/yaml_reader.h"
#include "harness/formats/trajectory_io.h"
#include "harness/run/external_localizer.h"
#include "harness/run/localizer_settings.h"
#include "harness/simulate/scenario_disturbances.h"
#include "harness/simulate/scenario_keys.h"
#include "localizer/geometry.h"
#include "localizer/pose2.h"
#include "sim/world_limits.h"
#include "sim/world_loader.h"

namespace hallway::harness {
namespace {

namespace fs = std::filesystem;
using config::YamlMap;
using localizer::deg_to_rad;

void read_robot(YamlMap y, sim::KobukiDef& r) {
  const bool kobuki = y.choice("model") == "turtlebot2";
  r.max_speed_mps = y.number("max_speed_mps", r.max_speed_mps);
  if (kobuki && r.max_speed_mps > 0.7)
    y.fail("max_speed_mps", "above a TurtleBot2's 0.7 m/s; expected a number in (0, 0.7], or model: generic");
  r.max_turn_rate_rad_s = y.degrees("max_turn_rate_deg_s", r.max_turn_rate_rad_s);
  if (kobuki && r.max_turn_rate_rad_s > localizer::kPi)
    y.fail("max_turn_rate_deg_s", "above a TurtleBot2's 180 deg/s; expected a number in (0, 180], or model: generic");
  r.max_accel_mps2 = y.number("max_accel_mps2", r.max_accel_mps2);
  r.max_turn_accel_rad_s2 = y.degrees("max_turn_accel_deg_s2", r.max_turn_accel_rad_s2);
  r.body_radius_m = y.number("body_radius_m", r.body_radius_m);
  y.finish();
}

void read_encoders(YamlMap y, sim::EncoderDef& e) {
  e.scale_sigma = y.number("scale_sigma", e.scale_sigma);
  e.slip_sigma_sqrt_m = y.number("slip_sigma_sqrt_m", e.slip_sigma_sqrt_m);
  e.rot_var_per_rad = y.number("rot_var_per_rad", e.rot_var_per_rad);
  e.rot_var_per_m = y.number("rot_var_per_m", e.rot_var_per_m);
  e.trans_var_per_m = y.number("trans_var_per_m", e.trans_var_per_m);
  e.trans_var_per_rad = y.number("trans_var_per_rad", e.trans_var_per_rad);
  e.slip = y.number("slip", e.slip);
  y.finish();
}

void read_gyro(YamlMap y, sim::GyroDef& g) {
  g.noise_sigma_rad_s = y.degrees("noise_sigma_deg_s", g.noise_sigma_rad_s);
  g.bias_rad_s = y.degrees("bias_deg_s", g.bias_rad_s);
  g.bias_sigma_rad_s = y.degrees("bias_sigma_deg_s", g.bias_sigma_rad_s);
  y.finish();
}

// An LMS111's fixed values, checked when the model is lms111 (the key table allows any scanner's).
void check_lms111(YamlMap& y, const sim::LidarDef& l) {
  const double res_deg = localizer::rad_to_deg(l.resolution_rad);
  if (std::abs(res_deg - 0.25) > 1e-9 && std::abs(res_deg - 0.5) > 1e-9)
    y.fail("resolution_deg", "an LMS111 scans at 0.25 or 0.5 deg; expected 0.25 or 0.5, or model: generic");
  if (localizer::rad_to_deg(l.fov_rad) > 270.0 + 1e-9)
    y.fail("fov_deg", "wider than an LMS111's 270 deg; expected a number in [1, 270], or model: generic");
  if (l.rate_hz != 25.0 && l.rate_hz != 50.0)
    y.fail("rate_hz", "an LMS111 scans at 25 or 50 Hz; expected 25 or 50, or model: generic");
  if (l.range_max_m > 20.0)
    y.fail("range_max_m", "beyond an LMS111's 20 m; expected a number in (0, 20], or model: generic");
}

void read_beam_model(YamlMap& y, sim::BeamModel& m) {
  m.range_sigma_per_m = y.number("range_sigma_per_m", m.range_sigma_per_m);
  m.short_rate = y.number("short_rate", m.short_rate);
  m.short_lambda_per_m = y.number("short_lambda_per_m", m.short_lambda_per_m);
  m.random_rate = y.number("random_rate", m.random_rate);
  if (m.short_rate + m.random_rate > 1.0) y.fail("random_rate", "short_rate + random_rate must be at most 1");
  m.dropout = y.number("dropout", m.dropout);
  m.dropout_per_range = y.number("dropout_per_range", m.dropout_per_range);
  m.dropout_per_incidence = y.number("dropout_per_incidence", m.dropout_per_incidence);
}

void read_lidar(YamlMap y, sim::LidarDef& l) {
  const bool lms111 = y.choice("model") == "lms111";
  l.resolution_rad = y.degrees("resolution_deg", l.resolution_rad);
  l.fov_rad = y.degrees("fov_deg", l.fov_rad);
  if (l.fov_rad / l.resolution_rad > 100000.0)
    y.fail("resolution_deg", "gives more than 100,000 beams over fov_deg; expected a coarser resolution");
  if (y.present("first_angle_deg")) l.first_angle_rad = deg_to_rad(y.required_number("first_angle_deg"));
  l.rate_hz = y.number("rate_hz", l.rate_hz);
  l.range_min_m = y.number("range_min_m", l.range_min_m);
  l.range_max_m = y.number("range_max_m", l.range_max_m);
  if (l.range_min_m >= l.range_max_m) y.fail("range_min_m", "must be below range_max_m");
  l.range_sigma_m = y.number("range_sigma_m", l.range_sigma_m);
  l.bearing_sigma_rad = y.degrees("bearing_sigma_deg", l.bearing_sigma_rad);
  l.systematic_m = y.number("systematic_m", l.systematic_m);
  read_beam_model(y, l.beam_model);
  if (y.present("mount")) l.T_base_laser = y.pose("mount", sim::kMaxMountOffset);
  if (lms111) check_lms111(y, l);
  y.finish();
}

// route.trajectory: a TUM file of timed poses, the first at the run's start (t − t₀), strictly
// increasing in time, at most kMaxTrajectoryPoses, each inside the world.
constexpr std::size_t kMaxTrajectoryPoses = 1000000;
constexpr std::uintmax_t kMaxTrajectoryBytes = 128u << 20;

std::vector<sim::TimedPose> read_trajectory(YamlMap& y, const std::string& scenario_path, const WorldExtent& extent) {
  const std::string name = y.string("trajectory", "");
  if (name.empty()) y.fail("trajectory", "expected the name of a TUM file");
  const fs::path file = (fs::path(scenario_path).parent_path() / name).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) y.fail("trajectory", file.string() + " is not a regular file");
  if (fs::file_size(file, ec) > kMaxTrajectoryBytes) y.fail("trajectory", file.string() + " is over 128 MiB");
  std::vector<double> t;
  std::vector<localizer::Pose2> poses;
  try {
    read_tum(file, t, poses);
  } catch (const std::exception& e) {
    y.fail("trajectory", e.what());
  }
  if (poses.size() < 2 || poses.size() > kMaxTrajectoryPoses)
    y.fail("trajectory", file.string() + " holds " + std::to_string(poses.size()) + " poses; expected 2 to 1,000,000");
  std::vector<sim::TimedPose> trajectory;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i > 0 && !(t[i] > t[i - 1]))
      y.fail("trajectory", file.string() + ": pose " + std::to_string(i + 1) + " is not later than the one before");
    if (!extent.contains(poses[i].translation()))
      y.fail("trajectory",
             file.string() + ": pose " + std::to_string(i + 1) + " is outside the world's extent " + extent.text);
    trajectory.push_back({t[i] - t[0], poses[i]});
  }
  return trajectory;
}

void read_route(YamlMap y, sim::SimConfig& s, const std::string& scenario_path, const WorldExtent& extent) {
  const double limit = s.robot.max_speed_mps;
  if (y.present("trajectory")) s.trajectory = read_trajectory(y, scenario_path, extent);
  s.tracker.cruise_speed_mps = y.number("speed_mps", s.tracker.cruise_speed_mps, 0.0, 1e9, true);
  if (s.tracker.cruise_speed_mps > limit)
    y.fail("speed_mps", "above the robot's top speed; expected a number in (0, " + std::to_string(limit) + "]");
  // Narrowed to the robot's top turn rate below.
  s.tracker.turn_rate_rad_s = y.degrees("turn_rate_deg_s", s.tracker.turn_rate_rad_s, 0.0, 1e9, true);
  if (s.tracker.turn_rate_rad_s > s.robot.max_turn_rate_rad_s + 1e-12)
    y.fail("turn_rate_deg_s", "above the robot's top turn rate (" +
                                  std::to_string(localizer::rad_to_deg(s.robot.max_turn_rate_rad_s)) + " deg/s)");
  s.tracker.reach_tolerance_m = y.number("reach_tolerance_m", s.tracker.reach_tolerance_m);
  s.no_progress_s = y.number("no_progress_s", s.no_progress_s);
  if (const YAML::Node w = y.node("waypoints")) {
    if (!w.IsSequence() || w.size() == 0) y.fail("waypoints", "expected a list of [x, y] points");
    for (const auto& p : w) {
      const auto v = config::read_numbers(y, p, "waypoints", 2);
      s.waypoints.emplace_back(v[0], v[1]);
    }
  }
  for (auto& c : y.maps("commands")) {
    sim::VelocityCommand cmd;
    cmd.duration_s = c.required_number("duration_s");
    cmd.v_mps = c.number("v_mps", cmd.v_mps, -limit, limit);
    const double max_w_deg_s = localizer::rad_to_deg(s.robot.max_turn_rate_rad_s);
    cmd.w_rad_s = c.degrees("w_deg_s", cmd.w_rad_s, -max_w_deg_s, max_w_deg_s);
    c.finish();
    s.commands.push_back(cmd);
  }
  if (int(!s.waypoints.empty()) + int(!s.commands.empty()) + int(!s.trajectory.empty()) != 1)
    y.fail("waypoints", "a route gives waypoints, commands or a trajectory (exactly one of them)");
  y.finish();
}

// An upper bound, (0, hi] in the key table; absent: not bounded.
std::optional<double> optional_bound(YamlMap& y, const std::string& key) {
  if (!y.present(key)) return std::nullopt;
  return y.required_number(key);
}

void check_variant(YamlMap& y, const std::string& key, const std::string& name) {
  if (localizer::is_variant_name(name)) return;
  std::string list;
  for (const auto& n : localizer::variant_names()) list += (list.empty() ? "" : ", ") + n;
  y.fail(key, "unknown variant '" + name + "'; expected one of " + list);
}

VariantBound read_variant_bound(YamlMap& v, const std::string& name);

Expectations read_expect(YamlMap y) {
  Expectations e;
  e.margin_note = y.string("margin", "");
  e.route_complete = y.boolean("route_complete", e.route_complete);
  for (auto& r : y.maps("ratios")) {
    RatioBound b;
    b.variant = r.required_string("variant");
    check_variant(r, "variant", b.variant);
    b.over = r.required_string("over");
    check_variant(r, "over", b.over);
    b.max_translation = optional_bound(r, "max_translation");
    b.max_rotation = optional_bound(r, "max_rotation");
    r.finish();
    e.ratios.push_back(b);
  }
  for (const auto& name : localizer::variant_names())
    if (auto m = y.optional_map(name)) e.variants.push_back(read_variant_bound(*m, name));
  // Bounds on --external localizers, by the NAME they will be given (skipped in a run without it).
  for (auto& m : y.maps("externals")) {
    const std::string name = m.required_string("variant");
    if (const std::string problem = external_name_problem(name); !problem.empty()) m.fail("variant", problem);
    e.variants.push_back(read_variant_bound(m, name));
  }
  y.finish();
  return e;
}

VariantBound read_variant_bound(YamlMap& v, const std::string& name) {
  VariantBound b;
  b.variant = name;
  b.max_rmse_translation_m = optional_bound(v, "max_rmse_translation_m");
  b.max_rmse_rotation_deg = optional_bound(v, "max_rmse_rotation_deg");
  b.max_kidnap_unrecovered = optional_bound(v, "max_kidnap_unrecovered");
  b.max_kidnap_median_recovery_s = optional_bound(v, "max_kidnap_median_recovery_s");
  b.max_confident_wrong_s = optional_bound(v, "max_confident_wrong_s");
  b.max_wrong_fix_s = optional_bound(v, "max_wrong_fix_s");
  b.max_ended_lost = optional_bound(v, "max_ended_lost");  // [0, 1]: 0 allowed
  v.finish();
  return b;
}

}  // namespace

Scenario load_scenario(const std::string& path) { return scenario_from_yaml(config::load_yaml_file(path), path); }

// The start and the waypoints must lie in the world (its geometry's bounding box), and the start
// must not put the robot into an obstacle: a start inside a wall would have Box2D push the body
// out on the first step, and a waypoint at 1e300 makes a run that drives off for ever.
static void check_route_in_world(YamlMap& y, const Scenario& sc, const WorldExtent& extent) {
  // The robot's whole body clear of the world (Box2D would shove it out at t = 0, and the
  // odometry would lie by the push).
  check_body_position(y, "start", sc.sim.start.translation(), sc.world, extent, sc.sim.robot.body_radius_m);
  for (std::size_t i = 0; i < sc.sim.waypoints.size(); ++i)
    if (!extent.contains(sc.sim.waypoints[i]))
      y.fail("route", "waypoint " + std::to_string(i + 1) + " is outside the world's extent " + extent.text);
}

// The localizer's map of the world (rasterized at map_resolution_m, with rasterize's 1 m margin)
// must stay within kMaxMapCells: a wall from (-10000, -10000) to (10000, 10000) at 0.05 m would
// ask for 160 GB. A map_server world keeps its own grid when the resolutions
// agree, and its image was bounded when it was read.
constexpr double kMaxMapCells = 1e8;

static void check_map_size(YamlMap& y, const Scenario& sc, const WorldExtent& world_extent) {
  const localizer::Bounds& b = world_extent.b;
  if (b.empty || (sc.world.grid && std::abs(sc.world.grid->resolution_m - sc.map_resolution_m) < 1e-12)) return;
  const Eigen::Vector2d extent = (b.max - b.min).array() + 2.0;
  const double cells = std::ceil(extent.x() / sc.map_resolution_m) * std::ceil(extent.y() / sc.map_resolution_m);
  if (cells > kMaxMapCells) {
    char what[300];
    std::snprintf(what, sizeof what,
                  "the world's map at %.3f m per cell would be %.0f x %.0f cells; at most 100,000,000 are allowed "
                  "(a coarser localizer.map_resolution_m, or a smaller world)",
                  sc.map_resolution_m, std::ceil(extent.x() / sc.map_resolution_m),
                  std::ceil(extent.y() / sc.map_resolution_m));
    y.fail("world", what);
  }
}

// `kidnap:` a list of {at_s, pose: [x, y, deg], resume_waypoint: N (1-based, optional)}, in
// increasing time, each pose inside the world and clear of its obstacles.
static void read_kidnaps(YamlMap& y, Scenario& sc, const WorldExtent& extent) {
  double last = -1.0;
  for (auto& k : y.maps("kidnap")) {
    sim::Kidnap kidnap;
    kidnap.at_s = k.required_number("at_s");
    if (kidnap.at_s <= last) k.fail("at_s", "kidnap times must increase");
    if (kidnap.at_s >= sc.sim.max_duration_s)
      k.fail("at_s", "after the run's end (max_duration_s " + config::number_text(sc.sim.max_duration_s) +
                         "); expected a time before it");
    last = kidnap.at_s;
    kidnap.pose = k.pose("pose", sim::kMaxExtent);
    check_body_position(k, "pose", kidnap.pose.translation(), sc.world, extent, sc.sim.robot.body_radius_m);
    if (k.present("resume_waypoint")) {
      const int w = k.integer("resume_waypoint", 1, 1, int(std::max<std::size_t>(1, sc.sim.waypoints.size())));
      kidnap.resume_waypoint = std::size_t(w - 1);
    }
    k.finish();
    sc.sim.kidnaps.push_back(kidnap);
  }
}

sim::WorldDef WorldMemo::operator()(const std::string& path) {
  auto it = entries_.find(path);
  if (it == entries_.end()) {
    Entry e;
    try {
      e.world = sim::load_world(path);
    } catch (const config::ConfigError& error) {
      e.refusal = error.what();
    }
    if (entries_.size() >= capacity_) return world_of(std::move(e));
    it = entries_.emplace(path, std::move(e)).first;
  }
  return world_of(it->second);
}

sim::WorldDef WorldMemo::world_of(Entry entry) {
  if (!entry.world) throw config::ConfigError(entry.refusal);
  return *std::move(entry.world);
}

Scenario scenario_from_yaml(const YAML::Node& root, const std::string& path, const WorldSource& world) {
  YamlMap y(root, path, "", &scenario_keys());
  Scenario sc;
  sc.file = path;
  sc.name = fs::path(path).stem().string();
  sc.description = y.string("description", "");
  const fs::path world_path = fs::path(path).parent_path() / y.required_string("world");
  try {
    sc.world = world(world_path.lexically_normal().string());
  } catch (const config::ConfigError& e) {
    // Keep the world's own message (its file and line) and say which scenario referred to it.
    y.fail("world", std::string(e.what()));
  }
  const int seed = y.integer("seed");
  const int seeds = y.integer("seeds");
  for (int i = 0; i < seeds; ++i) sc.seeds.push_back(std::uint64_t(seed) + std::uint64_t(i));  // no int overflow
  if (auto m = y.optional_map("robot")) read_robot(*m, sc.sim.robot);
  if (auto m = y.optional_map("encoders")) read_encoders(*m, sc.sim.encoders);
  if (auto m = y.optional_map("gyro")) read_gyro(*m, sc.sim.gyro);
  const std::string heading = y.choice("odometry_heading");
  sc.sim.heading = heading == "gyro" ? sim::HeadingSource::kGyro : sim::HeadingSource::kWheels;
  if (auto m = y.optional_map("lidar")) read_lidar(*m, sc.sim.lidar);
  sc.sim.start = y.pose("start", sim::kMaxExtent);
  const WorldExtent extent(sc.world);  // the world's bounding box, for every check below
  read_route(y.map("route"), sc.sim, path, extent);
  check_route_in_world(y, sc, extent);
  sc.sim.max_duration_s = y.number("max_duration_s", sc.sim.max_duration_s);
  sc.unknown_start = y.choice("localizer_start") == "unknown";
  read_kidnaps(y, sc, extent);
  read_disturbances(y, sc, extent);
  if (auto m = y.optional_map("localizer")) read_localizer(*m, sc.map_resolution_m, sc.localizer);
  check_map_size(y, sc, extent);
  if (const YAML::Node variants = y.node("variants")) {  // absent: Scenario's own default
    if (!variants.IsSequence() || variants.size() == 0) y.fail("variants", "expected a list of variant names");
    sc.variants.clear();
    for (const auto& v : variants) {
      const std::string name = v.IsScalar() ? v.Scalar() : "";
      check_variant(y, "variants", name);
      if (std::find(sc.variants.begin(), sc.variants.end(), name) != sc.variants.end())
        y.fail_at(v, "variants", "'" + name + "' is listed twice (its columns would be duplicated)");
      sc.variants.push_back(name);
    }
  }
  if (auto m = y.optional_map("expect")) sc.expect = read_expect(*m);
  y.finish();
  return sc;
}

}  // namespace hallway::harness
