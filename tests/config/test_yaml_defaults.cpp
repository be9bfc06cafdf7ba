// One home per default: a scenario whose blocks are given empty loads as the
// default-constructed structs, field by field (sim, disturbances, mapping drive, the localizer's
// matching, tracking and relocalization), and the key table's defaults are the structs' own, in
// the YAML's units.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "config/yaml_keys.h"
#include "harness/run/localizer_settings.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/scenario_keys.h"
#include "localizer/pose2.h"
#include "sim/world_keys.h"
#include "test_support.h"

using namespace hallway;
using config::KeySpec;

namespace {

const std::string kFixturePath = std::string(HALLWAY_SOURCE_DIR) + "/scenarios/key_table_fixture.yaml";

}  // namespace

// One home per default: a block given empty takes every field from its struct's
// default-constructed member, never from a value retyped in the loader or the key table.
namespace {

// The scenario with every block that has struct defaults given empty (the route and the people
// need their required keys).
YAML::Node empty_blocks_scenario(bool empty_localizer_sections) {
  YAML::Node root = YAML::Load(R"(world: ../worlds/corridor70.yaml
start: [1.0, 0.0, 0.0]
robot: {}
encoders: {}
gyro: {}
lidar: {}
route: {waypoints: [[68.5, 0.0]]}
people: [{from: [20, 0.5], to: [30, 0.5]}]
faults:
  dust: [{at_s: 20, duration_s: 1}]
  wheel_slip: [{at_s: 30, duration_s: 1}]
  push: [{at_s: 40, duration_s: 1}]
clutter:
  walls: [{from: [4, 0.5], to: [7, 0.5], openings: [{at: 1.5}]}]
map: {source: mapping_drive}
localizer: {}
)");
  if (empty_localizer_sections)
    for (const char* s :
         {"csm", "segmentation", "linefit", "environment", "fusion", "ransac", "icp", "gate", "recovery"})
      root["localizer"][s] = YAML::Node(YAML::NodeType::Map);
  return root;
}

#define SAME(field) CHECK(got.field == def.field)

void check_sim_defaults(const sim::SimConfig& got) {
  const sim::SimConfig def;
  SAME(robot.wheel_separation_m);
  SAME(robot.wheel_radius_m);
  SAME(robot.body_radius_m);
  SAME(robot.mass_kg);
  SAME(robot.max_speed_mps);
  SAME(robot.max_turn_rate_rad_s);
  SAME(robot.max_accel_mps2);
  SAME(robot.max_turn_accel_rad_s2);
  SAME(encoders.ticks_per_revolution);
  SAME(encoders.scale_sigma);
  SAME(encoders.slip_sigma_sqrt_m);
  SAME(encoders.rot_var_per_rad);
  SAME(encoders.rot_var_per_m);
  SAME(encoders.trans_var_per_m);
  SAME(encoders.trans_var_per_rad);
  SAME(encoders.slip);
  SAME(gyro.noise_sigma_rad_s);
  SAME(gyro.bias_rad_s);
  SAME(gyro.bias_sigma_rad_s);
  SAME(heading);
  SAME(lidar.fov_rad);
  SAME(lidar.resolution_rad);
  SAME(lidar.rate_hz);
  SAME(lidar.range_min_m);
  SAME(lidar.range_max_m);
  SAME(lidar.range_sigma_m);
  SAME(lidar.bearing_sigma_rad);
  SAME(lidar.systematic_m);
  CHECK(got.lidar.first_angle_rad == def.lidar.first_angle_rad);
  SAME(lidar.beam_model.range_sigma_per_m);
  SAME(lidar.beam_model.short_rate);
  SAME(lidar.beam_model.short_lambda_per_m);
  SAME(lidar.beam_model.random_rate);
  SAME(lidar.beam_model.dropout);
  SAME(lidar.beam_model.dropout_per_range);
  SAME(lidar.beam_model.dropout_per_incidence);
  SAME(lidar.T_base_laser.x);
  SAME(lidar.T_base_laser.y);
  SAME(lidar.T_base_laser.theta);
  SAME(tracker.cruise_speed_mps);
  SAME(tracker.turn_rate_rad_s);
  SAME(tracker.reach_tolerance_m);
  SAME(tracker.turn_in_place_above_rad);
  SAME(tracker.heading_gain);
  SAME(tracker.slow_down_m);
  SAME(physics_rate_hz);
  SAME(odometry_rate_hz);
  SAME(max_duration_s);
  SAME(no_progress_s);
  SAME(people_stop_distance_m);
  CHECK(got.kidnaps.empty());
  CHECK(got.commands.empty());
  CHECK(got.faults.lidar_blind.empty());
  SAME(faults.beam_dropout);
}

void check_disturbance_defaults(const sim::SimConfig& s) {
  REQUIRE(s.people.size() == 1);
  {
    const sim::Pedestrian def, &got = s.people[0];
    SAME(speed_mps);
    SAME(radius_m);
    SAME(start_s);
    SAME(pause_s);
    SAME(mass_kg);
  }
  REQUIRE(s.faults.dust.size() == 1);
  {
    const sim::DustBurst def, &got = s.faults.dust[0];
    SAME(fraction);
    SAME(max_range_m);
  }
  REQUIRE(s.faults.wheel_slip.size() == 1);
  {
    const sim::WheelSlip def, &got = s.faults.wheel_slip[0];
    SAME(slip);
  }
  REQUIRE(s.faults.push.size() == 1);
  {
    const sim::Push def, &got = s.faults.push[0];
    SAME(v_mps);
    SAME(w_rad_s);
  }
  // The wall and its opening: the geometry of WallDef's and OpeningDef's own defaults.
  sim::WallDef wall;
  wall.from = {4.0, 0.5};
  wall.to = {7.0, 0.5};
  sim::OpeningDef opening;
  opening.at_m = 1.5;
  wall.openings.push_back(opening);
  localizer::Geometry expected;
  sim::add_wall(wall, expected);
  REQUIRE(s.clutter.polygons.size() == expected.polygons.size());
  for (std::size_t i = 0; i < expected.polygons.size(); ++i) {
    REQUIRE(s.clutter.polygons[i].vertices.size() == expected.polygons[i].vertices.size());
    for (std::size_t j = 0; j < expected.polygons[i].vertices.size(); ++j)
      CHECK(s.clutter.polygons[i].vertices[j] == expected.polygons[i].vertices[j]);
  }
}

void check_mapping_drive_defaults(const harness::Scenario& sc) {
  REQUIRE(sc.mapping_drive);
  const sim::MappingDrive def, &got = *sc.mapping_drive;
  SAME(speed_mps);
  SAME(seed);
  SAME(scan_spacing_m);
  SAME(translation_sigma_m);
  SAME(rotation_sigma_rad);
  SAME(correlation_m);
}

// The localizer block: every bound key's member, compared exactly (the reader sets nothing else).
void check_localizer_defaults(const harness::Scenario& sc) {
  harness::LocalizerBlock got;
  got.map_resolution_m = sc.map_resolution_m;
  got.config = sc.localizer;
  for (const harness::LocalizerKey& k : harness::localizer_keys()) {
    INFO(k.key);
    CHECK(k.same(got, harness::LocalizerBlock{}));
  }
}

#undef SAME

}  // namespace

TEST_CASE("empty blocks take every field from the default-constructed structs", "[keys]") {
  for (const bool sections : {false, true}) {
    INFO((sections ? "localizer: every section given empty" : "localizer: {}"));
    const harness::Scenario sc = harness::scenario_from_yaml(empty_blocks_scenario(sections), kFixturePath);
    check_sim_defaults(sc.sim);
    check_disturbance_defaults(sc.sim);
    check_mapping_drive_defaults(sc);
    CHECK(sc.map_resolution_m == harness::LocalizerBlock{}.map_resolution_m);
    CHECK(sc.map_resolution_m == harness::Scenario{}.map_resolution_m);
    check_localizer_defaults(sc);
    CHECK(!sc.unknown_start);
  }
}

TEST_CASE("the key table's defaults are the structs' own in the YAML's units", "[keys]") {
  const auto row = [](const config::KeyBlock& b, const std::string& name) {
    const KeySpec* k = b.find(name);
    REQUIRE(k);
    REQUIRE(k->default_number);
    return *k->default_number;
  };
  const sim::SimConfig def;
  const config::KeyBlock& top = harness::scenario_keys();
  CHECK(row(top, "max_duration_s") == def.max_duration_s);
  // Given as rounded radians, printed as round degrees.
  CHECK(row(*top.find("robot")->block, "max_turn_rate_deg_s") == localizer::rad_to_deg(def.robot.max_turn_rate_rad_s));
  CHECK(config::number_text(row(*top.find("robot")->block, "max_turn_rate_deg_s")) == "180");
  CHECK(row(*top.find("route")->block, "turn_rate_deg_s") == 57.3);
  CHECK(localizer::deg_to_rad(row(*top.find("route")->block, "turn_rate_deg_s")) == def.tracker.turn_rate_rad_s);
  CHECK(row(*top.find("lidar")->block, "fov_deg") == 270.0);
  CHECK(localizer::deg_to_rad(row(*top.find("lidar")->block, "fov_deg")) == def.lidar.fov_rad);
  CHECK(row(*top.find("lidar")->block, "resolution_deg") == localizer::rad_to_deg(def.lidar.resolution_rad));
  CHECK(config::number_text(row(*top.find("lidar")->block, "resolution_deg")) == "0.5");
  CHECK(def.lidar.beams() == 541);
}
