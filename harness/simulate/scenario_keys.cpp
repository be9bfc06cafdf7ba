#include "harness/simulate/scenario_keys.h"

#include "harness/run/localizer_settings.h"
#include "harness/simulate/scenario.h"
#include "localizer/pose2.h"
#include "sim/world_keys.h"

namespace hallway::harness {
namespace {

using K = config::KeySpec;
using config::KeyBlock;
using localizer::rad_to_deg;

constexpr double kMaxSeed = 2147483647.0;

const sim::SimConfig& sim_defaults() {
  static const sim::SimConfig s;
  return s;
}

const KeyBlock& command_keys() {
  static const sim::VelocityCommand c;
  static const KeyBlock b{"route.commands",
                          "One velocity command, held for its duration",
                          {
                              K::number("duration_s", "s", 0.0).must().above(0.0, 1e5).about("how long").eg("4"),
                              K::number("v_mps", "m/s", c.v_mps)
                                  .in(-5.0, 5.0)
                                  .within("within ± robot.max_speed_mps")
                                  .about("forward speed")
                                  .eg("0.3"),
                              K::number("w_deg_s", "deg/s", rad_to_deg(c.w_rad_s))
                                  .in(-720.0, 720.0)
                                  .within("within ± robot.max_turn_rate_deg_s")
                                  .about("turn rate, counter-clockwise")
                                  .eg("-20"),
                          }};
  return b;
}

const KeyBlock& route_keys() {
  const sim::TrackerDef& t = sim_defaults().tracker;
  static const KeyBlock b{
      "route",
      "How the robot drives: waypoints, timed velocity commands or a trajectory (exactly one of them)",
      {
          K::number("speed_mps", "m/s", t.cruise_speed_mps)
              .above(0.0, 5.0)
              .within("at most robot.max_speed_mps")
              .about("cruise speed between waypoints")
              .eg("0.3"),
          K::number("turn_rate_deg_s", "deg/s", rad_to_deg(t.turn_rate_rad_s))
              .above(0.0, 720.0)
              .within("at most robot.max_turn_rate_deg_s")
              .about("turn rate when turning in place at a waypoint")
              .eg("45"),
          K::number("reach_tolerance_m", "m", t.reach_tolerance_m)
              .in(0.01, 5.0)
              .about("a waypoint counts as reached within this distance")
              .eg("0.2"),
          K::points("waypoints", "m")
              .also("inside the world's extent")
              .about("the points to drive through")
              .eg("[[68.5, 0], [1.5, 0]]"),
          K::number("no_progress_s", "s", sim_defaults().no_progress_s)
              .above(0.0, kDay)
              .about(
                  "a waypoint route ends (not completed) when the robot comes no closer to its waypoint for this long")
              .eg("120"),
          K::maps("commands", command_keys()).about("timed velocity commands").eg("[{duration_s: 4, v_mps: 0.3}]"),
          K::text("trajectory", "")
              .no_default()
              .also("relative to the scenario's folder")
              .about("a TUM file of timed poses to follow (a real log's, for its twin); t from 0, increasing")
              .eg("trajectory.tum"),
      }};
  return b;
}

const KeyBlock& kidnap_keys() {
  static const KeyBlock b{"kidnap",
                          "The robot lifted and put down elsewhere (in increasing time)",
                          {
                              K::number("at_s", "s", 0.0)
                                  .must()
                                  .above(0.0, kDay)
                                  .also("later than the kidnap before")
                                  .about("when")
                                  .eg("40"),
                              K::numbers("pose", 3, "m, m, deg")
                                  .must()
                                  .also(kInWorld)
                                  .about("where it is put down [x, y, yaw]; |yaw| <= 360 deg")
                                  .eg("[30, 0, 180]"),
                              K::integer("resume_waypoint", 1)
                                  .no_default()
                                  .in(1.0, kMaxSeed)
                                  .within("at most the number of waypoints")
                                  .about("the waypoint (1-based) to drive to next; absent: the route goes on")
                                  .eg("1"),
                          }};
  return b;
}

const KeyBlock& ratio_keys() {
  const std::vector<std::string>& names = localizer::variant_names();
  static const KeyBlock b{"expect.ratios",
                          "A bound on one variant's RMSE over another's",
                          {
                              K::choice("variant", "", names).must().about("the variant bounded").eg("csm_linefit"),
                              K::choice("over", "", names).must().about("the baseline").eg("csm"),
                              K::number("max_translation", "", 0.0)
                                  .no_default()
                                  .above(0.0, 100.0)
                                  .about("translation RMSE ratio at most")
                                  .eg("1.1"),
                              K::number("max_rotation", "", 0.0)
                                  .no_default()
                                  .above(0.0, 100.0)
                                  .about("rotation RMSE ratio at most")
                                  .eg("1.2"),
                          }};
  return b;
}

const KeyBlock& variant_bound_keys() {
  static const KeyBlock b{"expect.<variant>",
                          "Bounds on one variant's metrics (metrics.json), means over the seeds; absent: not bounded",
                          {
                              K::number("max_rmse_translation_m", "m", 0.0)
                                  .no_default()
                                  .above(0.0, 1e3)
                                  .about("translation RMSE")
                                  .eg("0.013"),
                              K::number("max_rmse_rotation_deg", "deg", 0.0)
                                  .no_default()
                                  .above(0.0, 360.0)
                                  .about("rotation RMSE")
                                  .eg("0.04"),
                              K::number("max_kidnap_unrecovered", "", 0.0)
                                  .no_default()
                                  .above(0.0, 1.0)
                                  .about("fraction of kidnaps not recovered within 2 s")
                                  .eg("0.5"),
                              K::number("max_kidnap_median_recovery_s", "s", 0.0)
                                  .no_default()
                                  .above(0.0, 1e5)
                                  .about("median recovery time")
                                  .eg("3"),
                              K::number("max_confident_wrong_s", "s", 0.0)
                                  .no_default()
                                  .above(0.0, 1e5)
                                  .about("longest stretch confidently wrong")
                                  .eg("2"),
                              K::number("max_wrong_fix_s", "s", 0.0)
                                  .no_default()
                                  .above(0.0, 1e5)
                                  .about("longest stretch on a wrong fix")
                                  .eg("2"),
                              K::number("max_ended_lost", "", 0.0)
                                  .no_default()
                                  .in(0.0, 1.0)
                                  .about("fraction of seeds that end the run lost (0 allowed)")
                                  .eg("0"),
                          }};
  return b;
}

// expect.externals: the same bounds for an --external localizer, named by its variant key.
const KeyBlock& external_bound_keys() {
  static const KeyBlock b = [] {
    KeyBlock e{"expect.externals",
               "Bounds on an --external NAME=COMMAND localizer (docs/external-protocol.md); skipped (JUnit: "
               "skipped) in a run without that NAME",
               {K::text("variant", "")
                    .must()
                    .about("the NAME of --external NAME=COMMAND: lower-case letters, digits and _, not a built-in "
                           "variant")
                    .eg("mine")}};
    for (const K& k : variant_bound_keys().keys) e.keys.push_back(k);
    return e;
  }();
  return b;
}

const KeyBlock& expect_keys() {
  static const KeyBlock b = [] {
    KeyBlock e{"expect",
               "The bounds CI asserts (exit status 1 when one fails)",
               {
                   K::text("margin", "")
                       .about("how the bounds were set (from measurement, with what margin)")
                       .eg("measured on 2026-12-15, plus 30 %"),
                   K::flag("route_complete", true)
                       .about("the route must be done (false: a run that ends by time or lack of progress may pass)")
                       .eg("false"),
                   K::maps("ratios", ratio_keys())
                       .about("ratio bounds")
                       .eg("[{variant: csm_linefit, over: csm, max_translation: 1.1}]"),
                   K::maps("externals", external_bound_keys())
                       .about("bounds on --external localizers")
                       .eg("[{variant: mine, max_rmse_translation_m: 0.03}]"),
               }};
    for (const std::string& name : localizer::variant_names())
      e.keys.push_back(
          K::map(name, variant_bound_keys()).about("bounds of " + name).eg("{max_rmse_translation_m: 0.02}"));
    return e;
  }();
  return b;
}

std::vector<K> simulation_rows() {
  const sim::SimConfig& s = sim_defaults();
  return {
      K::map("robot", robot_keys()).about("the base's limits").eg("{max_speed_mps: 0.5}"),
      K::map("encoders", encoder_keys()).about("wheel encoder errors").eg("{scale_sigma: 0.005}"),
      K::map("gyro", gyro_keys()).about("gyro errors").eg("{bias_deg_s: 0.05}"),
      K::choice("odometry_heading", s.heading == sim::HeadingSource::kGyro ? "gyro" : "wheels", {"gyro", "wheels"})
          .about("the odometry's heading from the gyro or from the wheels alone")
          .eg("wheels"),
      K::map("lidar", lidar_keys()).about("the laser scanner").eg("{rate_hz: 50}"),
      K::numbers("start", 3, "m, m, deg")
          .must()
          .also(kInWorld)
          .about("the robot's start pose [x, y, yaw]; |yaw| <= 360 deg")
          .eg("[1, 0, 0]"),
      K::map("route", route_keys()).must().about("how the robot drives").eg("{waypoints: [[68.5, 0]]}"),
      K::number("max_duration_s", "s", s.max_duration_s)
          .above(0.0, kDay)
          .about("the run stops here even if the route is not done")
          .eg("600"),
      K::choice("localizer_start", "known", {"known", "unknown"})
          .about("unknown: the variants begin without a pose and must localize globally")
          .eg("unknown"),
      K::maps("kidnap", kidnap_keys()).about("kidnaps").eg("[{at_s: 40, pose: [30, 0, 180]}]"),
  };
}

}  // namespace

const KeyBlock& scenario_keys() {
  static const KeyBlock b = [] {
    KeyBlock r{"scenario",
               "A scenario: world, robot, sensors, route, the localizer variants and the bounds CI asserts",
               {
                   K::text("description", "").about("free text for the report").eg("corridor70 there and back"),
                   K::text("world", "")
                       .must()
                       .about("the world file, relative to the scenario's folder")
                       .eg("../worlds/corridor70.yaml"),
                   K::integer("seed", 1.0).in(0.0, kMaxSeed).about("the first seed (--seed overrides)").eg("7"),
                   K::integer("seeds", 1.0)
                       .in(1.0, 1000.0)
                       .about("seeds run: seed .. seed + seeds - 1 (--seeds overrides)")
                       .eg("5"),
               }};
    for (auto& k : simulation_rows()) r.keys.push_back(k);
    for (auto& k : disturbance_rows()) r.keys.push_back(k);
    r.keys.push_back(K::map("localizer", localizer_block())
                         .about("the localizer's settings (also --set localizer.KEY=V)")
                         .eg("{map_resolution_m: 0.05}"));
    K variants = K::name_list("variants", localizer::variant_names())
                     .about("the localizer variants run")
                     .eg("[odometry, csm, csm_linefit]");
    for (const std::string& name : Scenario{}.variants)
      variants.default_text += (variants.default_text.empty() ? "[" : ", ") + name;
    variants.default_text += "]";
    r.keys.push_back(variants);
    r.keys.push_back(
        K::map("expect", expect_keys()).about("bounds CI asserts").eg("{csm: {max_rmse_translation_m: 0.013}}"));
    return r;
  }();
  return b;
}

}  // namespace hallway::harness
