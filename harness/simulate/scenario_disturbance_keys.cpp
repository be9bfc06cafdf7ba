// The key table of a scenario's world that fights back: people, faults and the mapping drive
// (read by scenario_disturbances.cpp).
#include "harness/simulate/scenario_keys.h"
#include "localizer/pose2.h"
#include "sim/disturbances.h"
#include "sim/mapping_drive.h"
#include "sim/world_keys.h"

namespace hallway::harness {
namespace {

using K = config::KeySpec;
using config::KeyBlock;
using localizer::rad_to_deg;

const KeyBlock& person_keys() {
  static const sim::Pedestrian p;
  static const KeyBlock b{
      "people",
      "A person walking from -> to -> from ... for the whole run",
      {
          K::numbers("from", 2, "m").must().also(kInWorld).about("one end of the walk [x, y]").eg("[20, 0.5]"),
          K::numbers("to", 2, "m")
              .must()
              .also("inside the world's extent, at least 0.1 m from `from`")
              .about("the other end")
              .eg("[30, 0.5]"),
          K::number("speed_mps", "m/s", p.speed_mps).above(0.0, 3.0).about("walking pace").eg("1.0"),
          K::number("radius_m", "m", p.radius_m).in(0.05, 1.0).about("the person at lidar height, a circle").eg("0.3"),
          K::number("start_s", "s", p.start_s).in(0.0, kDay).about("stands at `from` until then").eg("10"),
          K::number("pause_s", "s", p.pause_s).in(0.0, 3600.0).about("pause at each end").eg("2"),
      }};
  return b;
}

std::vector<K> window_rows() {
  return {
      K::number("at_s", "s", 0.0).must().in(0.0, kDay).about("start of the fault").eg("30"),
      K::number("duration_s", "s", 0.0).must().above(0.0, 3600.0).about("how long it lasts").eg("2"),
  };
}

KeyBlock window_block(std::string id, std::string title, std::vector<K> more) {
  KeyBlock b{std::move(id), std::move(title), window_rows()};
  for (auto& k : more) b.keys.push_back(std::move(k));
  return b;
}

const KeyBlock& blind_keys() {
  static const KeyBlock b = window_block("faults.lidar_blind", "The lidar blind: every beam a no-return", {});
  return b;
}

const KeyBlock& dust_keys() {
  static const sim::DustBurst d;
  static const KeyBlock b =
      window_block("faults.dust", "A burst of dust: a fraction of the beams are spurious short returns",
                   {
                       K::number("fraction", "", d.fraction).above(0.0, 1.0).about("of the beams, per scan").eg("0.5"),
                       K::number("max_range_m", "m", d.max_range_m)
                           .above(0.0, 100.0)
                           .about("a spurious return lies between the lidar's minimum and this")
                           .eg("2"),
                   });
  return b;
}

const KeyBlock& slip_keys() {
  static const sim::WheelSlip w;
  static const KeyBlock b = window_block(
      "faults.wheel_slip", "The wheels slip: the body moves (1 - slip) of what the wheels turn",
      {K::number("slip", "", w.slip).above(0.0, 1.0).about("fraction of the wheels' motion lost").eg("0.3")});
  return b;
}

const KeyBlock& push_keys() {
  static const sim::Push p;
  static const KeyBlock b = window_block(
      "faults.push", "The robot pushed: this command replaces the route's during the window",
      {
          K::number("v_mps", "m/s", p.v_mps).in(-0.7, 0.7).about("forward speed").eg("0.25"),
          K::number("w_deg_s", "deg/s", rad_to_deg(p.w_rad_s)).in(-180.0, 180.0).about("turn rate").eg("-40"),
      });
  return b;
}

const KeyBlock& odometry_lie_keys() {
  static const KeyBlock b = window_block(
      "faults.odometry_lie", "The odometry lies: translation with the wrong sign, or no motion, during the window",
      {K::choice("mode", "reverse", {"reverse", "freeze"})
           .about("reverse: the translation reported with the wrong sign; freeze: no motion reported")
           .eg("freeze")});
  return b;
}

const KeyBlock& odometry_jump_keys() {
  static const KeyBlock b{
      "faults.odometry_jump",
      "The odometry pose jumps once by a step in the robot frame",
      {
          K::number("at_s", "s", 0.0).must().in(0.0, kDay).about("when the odometry jumps").eg("60"),
          K::numbers("step", 3, "m, m, deg")
              .must()
              .also("|dx|, |dy| <= 100 m, |dtheta| <= 180 deg")
              .about("the jump [dx, dy, dtheta] in the robot frame")
              .eg("[0.5, 0, 10]"),
      }};
  return b;
}

const KeyBlock& fault_keys() {
  static const sim::Faults f;
  static const KeyBlock b{
      "faults",
      "Sensor and motion faults at given times",
      {
          K::maps("lidar_blind", blind_keys()).about("blind windows").eg("[{at_s: 30, duration_s: 2}]"),
          K::maps("dust", dust_keys()).about("dust bursts").eg("[{at_s: 50, duration_s: 1.5}]"),
          K::maps("wheel_slip", slip_keys()).about("wheel-slip bursts").eg("[{at_s: 100, duration_s: 1}]"),
          K::maps("push", push_keys()).about("pushes").eg("[{at_s: 71, duration_s: 3}]"),
          K::maps("odometry_lie", odometry_lie_keys())
              .about("odometry that reverses or freezes (replay's --odometry-reverse, --odometry-freeze)")
              .eg("[{at_s: 40, duration_s: 10, mode: reverse}]"),
          K::maps("odometry_jump", odometry_jump_keys())
              .about("odometry pose jumps (replay's --odometry-jump)")
              .eg("[{at_s: 60, step: [0.5, 0, 10]}]"),
          K::number("beam_dropout", "", f.beam_dropout)
              .in(0.0, 0.999)
              .about("probability that a reading is dropped, the whole run (replay's --beam-dropout)")
              .eg("0.05"),
      }};
  return b;
}

const KeyBlock& mapping_drive_keys() {
  static const sim::MappingDrive d;
  static const KeyBlock b{
      "map",
      "The localizer's map: the world's geometry, or made by a simulated mapping drive",
      {
          K::choice("source", "world", {"world", "mapping_drive"})
              .about("mapping_drive: a SLAM-like map with correlated pose errors (sim/mapping_drive.h)")
              .eg("mapping_drive"),
          K::numbers("start", 3, "m, m, deg")
              .also(kInWorld)
              .about("the drive's start [x, y, yaw] (default: the scenario's); |yaw| <= 360 deg")
              .eg("[1, 0, 0]"),
          K::points("waypoints", "m")
              .also("inside the world's extent")
              .about("the drive's route (default: the route's waypoints)")
              .eg("[[68, 0], [1, 0]]"),
          K::number("speed_mps", "m/s", d.speed_mps)
              .above(0.0, 0.7)
              .within("at most robot.max_speed_mps")
              .about("the drive's speed")
              .eg("0.3"),
          K::integer("seed", double(d.seed)).in(0.0, 2147483647.0).about("the drive's own seed").eg("7"),
          K::number("scan_spacing_m", "m", d.scan_spacing_m)
              .in(0.01, 10.0)
              .about("a scan is inserted every this far")
              .eg("0.5"),
          K::number("translation_sigma_m", "m", d.translation_sigma_m)
              .in(0.0, 1.0)
              .about("σ of the x and y error")
              .eg("0.05"),
          K::number("rotation_sigma_deg", "deg", rad_to_deg(d.rotation_sigma_rad))
              .in(0.0, 10.0)
              .about("σ of the heading error")
              .eg("0.5"),
          K::number("correlation_m", "m", d.correlation_m)
              .above(0.0, 1e4)
              .about("distance over which the pose error is correlated")
              .eg("20"),
      }};
  return b;
}

}  // namespace

std::vector<config::KeySpec> disturbance_rows() {
  return {
      K::maps("people", person_keys()).about("people walking").eg("[{from: [20, 0.5], to: [30, 0.5]}]"),
      K::map("faults", fault_keys()).about("sensor and motion faults").eg("{beam_dropout: 0.05}"),
      K::map("clutter", sim::primitive_keys())
          .about("static shapes in the world but not in the localizer's map")
          .eg("{boxes: [{center: [12.5, -0.65], size: [0.5, 0.5]}]}"),
      K::map("map", mapping_drive_keys()).about("where the localizer's map comes from").eg("{source: mapping_drive}"),
  };
}

}  // namespace hallway::harness
