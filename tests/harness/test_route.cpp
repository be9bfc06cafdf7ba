// A run has to show its route: one that is not done (ended by max_duration_s or for lack of
// progress) fails unless the scenario says it may, metrics.json and report.md say how it ended,
// and a kidnap the run never reached is not an event a bound can pass on.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.h"
#include "short_scenario.h"
#include "test_support.h"

using namespace hallway;
using test::cli;
using test::short_scenario;

namespace {

nlohmann::json metrics_of(const test::TempDir& dir, const std::string& name) {
  return nlohmann::json::parse(test::read_file(dir.file("out/" + name + "/metrics.json")));
}

// The second waypoint lies in the south wall's body (y = 0.8-1.0): the robot pushes against
// the wall, never within reach of it.
const std::string kIntoTheWall = "  speed_mps: 0.5\n  no_progress_s: 5\n  waypoints: [[4.0, 2.0], [4.0, 0.9]]\n";

}  // namespace

// [slow]: a drive that waits out route.no_progress_s (60 s simulated); the Release build runs it.
TEST_CASE("a route the robot cannot finish ends for lack of progress and fails the run", "[harness][route][slow]") {
  test::TempDir dir("route");
  const std::string bound = "max_duration_s: 300\nexpect:\n  csm: {max_rmse_translation_m: 1.0}\n";
  const std::string stuck = short_scenario(dir, "stuck", bound, kIntoTheWall);
  const auto [code, err] = cli({"run", stuck, "--out", dir.file("out"), "--no-figures"});
  INFO(err);
  CHECK(code == 1);
  const nlohmann::json m = metrics_of(dir, "stuck");
  CHECK(m["passed"] == false);
  CHECK(m["route"]["completed"] == false);
  CHECK(m["route"]["ended_by"] == "no_progress");
  CHECK(m["route"]["waypoints_reached"] == 1);
  CHECK(m["route"]["waypoints"] == 2);
  // Ended some 5 s after the robot stopped closing in, long before max_duration_s.
  CHECK(m["per_seed"]["1"]["simulation"]["simulated_s"].get<double>() < 30.0);
  bool route_check_failed = false;
  for (const auto& c : m["expect"]["checks"])
    if (c["what"] == "route seeds_completed >=") route_check_failed = c["passed"] == false;
  CHECK(route_check_failed);
  CHECK_THAT(test::read_file(dir.file("out/stuck/report.md")), Catch::Contains("Route not completed"));

  // The scenario may allow it; the csm bound alone then decides.
  const std::string allowed = short_scenario(dir, "allowed", bound + "  route_complete: false\n", kIntoTheWall);
  CHECK(cli({"run", allowed, "--out", dir.file("out"), "--no-figures"}).first == 0);

  // Time up before the route is done: the same failure, ended by max_duration.
  const std::string late = short_scenario(dir, "late", "max_duration_s: 3\n");
  CHECK(cli({"run", late, "--out", dir.file("out"), "--no-figures"}).first == 1);
  CHECK(metrics_of(dir, "late")["route"]["ended_by"] == "max_duration");

  // A route that is done says so.
  const std::string done = short_scenario(dir, "done");
  CHECK(cli({"run", done, "--out", dir.file("out"), "--no-figures"}).first == 0);
  const nlohmann::json d = metrics_of(dir, "done");
  CHECK(d["route"]["completed"] == true);
  CHECK(d["route"]["ended_by"] == "route_done");
  CHECK(d["route"]["waypoints_reached"] == 2);
}

TEST_CASE("a trajectory the robot cannot follow is not a completed route", "[harness][route]") {
  test::TempDir dir("route_trajectory");
  // From the south corridor north through the inner block's wall at y = 3, in 16 s.
  std::string tum;
  for (int i = 0; i <= 16; ++i)
    tum += std::to_string(double(i)) + " 4.5 " + std::to_string(2.0 + 0.25 * i) + " 0 0 0 0.7071068 0.7071068\n";
  test::write_file(dir.file("through_wall.tum"), tum);
  const std::string sc = test::short_scenario(dir, "wall", "", "  trajectory: through_wall.tum\n");
  std::string text = test::read_file(sc);
  text.replace(text.find("start: [2.0, 2.0, 0.0]"), 22, "start: [4.5, 2.0, 90]");
  test::write_file(sc, text);
  const auto [code, err] = cli({"run", sc, "--out", dir.file("out"), "--no-figures"});
  INFO(err);
  CHECK(code == 1);
  const nlohmann::json m = metrics_of(dir, "wall");
  CHECK(m["route"]["completed"] == false);
  CHECK(m["route"]["ended_by"] == "no_progress");
  CHECK(m["route"]["waypoints_reached"] == 0);  // a trajectory has no waypoints
}

TEST_CASE("a kidnap after the run's end is refused, one the run never reached is not an event", "[harness][route]") {
  test::TempDir dir("route_kidnap");
  const std::string after = short_scenario(dir, "after", "max_duration_s: 60\nkidnap: [{at_s: 90, pose: [8, 2, 0]}]\n");
  const auto [code, err] = cli({"run", after, "--out", dir.file("out")});
  CHECK(code == 2);
  CHECK_THAT(err, Catch::Contains("at_s") && Catch::Contains("after the run's end"));

  // The route is done after some 15 s; the kidnap at 100 s never happens, so a bound on the
  // kidnaps' recovery has nothing to hold on.
  const std::string never = short_scenario(
      dir, "never", "kidnap: [{at_s: 100, pose: [8, 2, 0]}]\nexpect:\n  csm: {max_kidnap_unrecovered: 0.5}\n");
  const auto [never_code, never_err] = cli({"run", never, "--out", dir.file("out"), "--no-figures"});
  INFO(never_err);
  CHECK(never_code == 1);
  const nlohmann::json m = metrics_of(dir, "never");
  CHECK(m["route"]["completed"] == true);
  const nlohmann::json& check = m["expect"]["checks"][0];
  CHECK(check["what"] == "csm kidnap_unrecovered");
  CHECK(check["measured"] == false);
  CHECK(check["passed"] == false);
}
