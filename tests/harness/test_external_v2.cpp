// Protocol version 2 of --external (docs/external-protocol.md): a slow start-up has its own
// timeout and is reported apart from the time per pose; `lost` answers count as lost in the
// tracking and kidnap figures; a reported covariance is scored as NEES; version 1 is unchanged.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.h"
#include "short_scenario.h"
#include "test_support.h"

namespace hallway {
namespace {

using nlohmann::json;

// A version-2 client in Python (line-buffered; mawk would wait for a full input block): `ready`
// after the start's ODOM line, then per scan the odometry pose with `state` (from t >= lost_from_s
// on: lost) and `extra` appended.
std::string client(const test::TempDir& dir, const std::string& extra, double lost_from_s = 1e9,
                   const std::string& state = "tracking") {
  const std::string script = dir.file("client.py");
  test::write_file(script,
                   "import sys\n"
                   "lost_from, extra, state = float(sys.argv[1]), sys.argv[2], sys.argv[3]\n"
                   "for n, line in enumerate(sys.stdin, 1):\n"
                   "    if n == 4:\n"
                   "        print('ready', flush=True)\n"
                   "    w = line.split()\n"
                   "    if w and w[0] == 'ODOM':\n"
                   "        pose, t = w[1:4], float(w[7])\n"
                   "    elif w and w[0] == 'ROBOTLASER1':\n"
                   "        print(' '.join(pose + ['lost' if t >= lost_from else state] + extra.split()), flush=True)\n"
                   "    elif w and w[0] == 'end':\n"
                   "        break\n");
  return "python3 " + script + " " + std::to_string(lost_from_s) + " '" + extra + "' " + state;
}

json v2_metrics(const test::TempDir& dir, const std::string& name) {
  return json::parse(test::read_file(dir.file("out/" + name + "/metrics.json")));
}

}  // namespace

TEST_CASE("protocol 2: a 2 s start-up passes a 0.5 s answer timeout and is not a pose's time", "[external]") {
  test::TempDir dir("external_v2_slow");
  const std::string slow = std::string("ext=sleep 2; exec ") + HALLWAY_EXTERNAL_CSM;
  const std::string scenario = test::short_scenario(dir, "slow");
  auto [code, err] = test::cli({"run", scenario, "--out", dir.file("out"), "--no-figures", "--variants", "csm",
                                "--external-protocol", "2", "--external-timeout-s", "0.5", "--external", slow});
  INFO(err);
  REQUIRE(code == 0);
  const json m = v2_metrics(dir, "slow");
  const json& ext = m["variants"]["ext"];
  CHECK(ext["startup_wall_s"].get<double>() >= 2.0);
  CHECK(ext["mean_ms_per_scan"].get<double>() < 400.0);
  CHECK(m["variants"]["csm"]["startup_wall_s"].get<double>() < 1.0);
  CHECK(ext["tracking"]["lost_scans"].get<double>() == 0.0);  // it says `tracking` while csm tracks
  // report.md's cost table states the start-up in its own column: ext's row ends with "| 2.xxx s |".
  const std::string report = test::read_file(dir.file("out/slow/report.md"));
  const auto cost = report.find("## Cost");
  REQUIRE(cost != std::string::npos);
  const auto row = report.find("| ext | ", cost);
  REQUIRE(row != std::string::npos);
  const std::string line = report.substr(row, report.find('\n', row) - row);
  CHECK_THAT(line, Catch::Matches(R"(.* \| [2-9]\.\d{3} s \|)"));
  // Version 1 has no `ready`: the same start-up is the first answer's, and 0.5 s fails it.
  std::tie(code, err) = test::cli({"run", scenario, "--out", dir.file("out1"), "--no-figures", "--variants", "csm",
                                   "--external-timeout-s", "0.5", "--external", slow});
  CHECK(code == 1);
  CHECK_THAT(test::read_file(dir.file("out1/slow/metrics.json")),
             Catch::Contains("gave no answer within the timeout at scan 0"));
}

TEST_CASE("protocol 2: lost answers are lost in the tracking and kidnap figures, as a built-in's", "[external]") {
  test::TempDir dir("external_v2_lost");
  // The robot is carried 2 m on at t = 3 s; the client reports lost from 3.2 s on.
  const std::string scenario = test::short_scenario(dir, "kidnap", "kidnap: [{at_s: 3.0, pose: [6.0, 2.0, 0.0]}]\n");
  const auto [code, err] = test::cli({"run", scenario, "--out", dir.file("out"), "--no-figures", "--variants",
                                      "odometry", "--external-protocol", "2", "--external",
                                      "lost=" + client(dir, "", 3.2), "--external", "never=" + client(dir, "")});
  INFO(err);
  REQUIRE(code == 0);
  const json m = v2_metrics(dir, "kidnap");
  const json& lost = m["variants"]["lost"];
  CHECK(lost["kidnap"]["events"].get<double>() == 1.0);
  CHECK(lost["kidnap"]["detected"].get<double>() == 1.0);
  CHECK(lost["tracking"]["lost_scans"].get<double>() > 10.0);
  CHECK(lost["tracking"]["ended_lost"].get<double>() == 1.0);
  const json& never = m["variants"]["never"];
  CHECK(never["kidnap"]["detected"].get<double>() == 0.0);
  CHECK(never["tracking"]["lost_scans"].get<double>() == 0.0);
}

TEST_CASE("protocol 2: a reported covariance is scored as NEES against the truth", "[external]") {
  test::TempDir dir("external_v2_cov");
  const std::string scenario = test::short_scenario(dir, "cov");
  const auto [code, err] = test::cli(
      {"run", scenario, "--out", dir.file("out"), "--no-figures", "--variants", "odometry", "--external-protocol", "2",
       "--external", "tight=" + client(dir, "0.01 0 0 0.01 0 0.001"), "--external",
       "loose=" + client(dir, "0.04 0 0 0.04 0 0.004"), "--external", "none=" + client(dir, "")});
  INFO(err);
  REQUIRE(code == 0);
  const json m = v2_metrics(dir, "cov");
  const json& tight = m["variants"]["tight"]["covariance"];
  const json& loose = m["variants"]["loose"]["covariance"];
  REQUIRE(tight.is_object());
  CHECK(tight["poses"].get<double>() > 100.0);
  CHECK(tight["poses"] == loose["poses"]);
  CHECK(tight["nees_mean"].get<double>() > 0.0);
  // The same errors under four times the covariance: a quarter of the NEES.
  CHECK(loose["nees_mean"].get<double>() == Approx(tight["nees_mean"].get<double>() / 4.0).epsilon(1e-6));
  CHECK_FALSE(m["variants"]["none"].contains("covariance"));
  CHECK_FALSE(m["variants"]["odometry"].contains("covariance"));
}

TEST_CASE("protocol 2: not ready, a bad state or covariance fail their own variant, version 1 stays strict",
          "[external]") {
  test::TempDir dir("external_v2_bad");
  const std::string scenario = test::short_scenario(dir, "bad");
  const std::vector<std::string> args{
      "run", scenario, "--out", dir.file("out"), "--no-figures", "--variants", "odometry", "--external-protocol", "2",
      // 3 s: the Python clients of the same run must be ready within it under CI's load
      "--external-startup-timeout-s", "3", "--external", "asleep=exec sleep 30", "--external",
      "hello=echo hello; exec sleep 30", "--external", "maybe=" + client(dir, "", 1e9, "maybe"), "--external",
      "negative=" + client(dir, "-1 0 0 1 0 1"), "--external", "skew=" + client(dir, "1 2 0 1 0 1"), "--external",
      "nan=" + client(dir, "1 0 0 nan 0 1")};
  const auto [code, err] = test::cli(args);
  INFO(err);
  CHECK(code == 1);
  const std::string metrics = test::read_file(dir.file("out/bad/metrics.json"));
  CHECK_THAT(metrics, Catch::Contains("was not ready within the start-up timeout (3 s, --external-startup-timeout-s)"));
  CHECK_THAT(metrics, Catch::Contains("answered 'hello' at the start; expected 'ready' (protocol 2)"));
  CHECK_THAT(metrics, Catch::Contains("the state is 'maybe'"));
  CHECK_THAT(metrics, Catch::Contains("the covariance has a negative variance"));
  CHECK_THAT(metrics, Catch::Contains("the covariance is not positive semi-definite"));
  CHECK_THAT(metrics, Catch::Contains("covariance entry 4 is not a finite number"));
  // Version 1 takes three numbers only, and the start-up timeout is version 2's.
  test::TempDir dir1("external_v1_strict");
  const std::string v1 = test::short_scenario(dir1, "v1");
  auto [code1, err1] =
      test::cli({"run", v1, "--out", dir1.file("out"), "--no-figures", "--variants", "odometry", "--external",
                 "four=while read l; do case $l in ROBOTLASER1*) echo 1 2 3 tracking;; esac; done"});
  CHECK(code1 == 1);
  CHECK_THAT(test::read_file(dir1.file("out/v1/metrics.json")),
             Catch::Contains("answered '1 2 3 tracking' at scan 0; expected one line 'X Y THETA'"));
  std::tie(code1, err1) =
      test::cli({"run", v1, "--out", dir1.file("out"), "--external-startup-timeout-s", "5", "--external", "x=true"});
  CHECK(code1 == 2);
  CHECK(err1.find("protocol 2 only") != std::string::npos);
  std::tie(code1, err1) = test::cli({"run", v1, "--out", dir1.file("out"), "--external-protocol", "3"});
  CHECK(code1 == 2);
  CHECK(err1.find("expected 1 or 2") != std::string::npos);
}

}  // namespace hallway
