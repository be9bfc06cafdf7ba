// The glue: the run loop's outputs, determinism of whole runs (same seed, two processes, any number
// of jobs), sensors.clf as CARMEN readers read it, JSON, sweeps and shards, and the command line's
// exit codes. A scenario file's errors are test_scenario_input.cpp, eqs 11-13 test_eval.cpp.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_support.h"
#include "harness/app/cli.h"
#include "harness/bench/pipeline_bench.h"
#include "harness/formats/carmen_log.h"
#include "harness/formats/json.h"
#include "harness/formats/trajectory_io.h"
#include "short_scenario.h"
#include "test_support.h"

using namespace hallway;
namespace fs = std::filesystem;

namespace {

using test::cli;
using test::short_scenario;

}  // namespace

TEST_CASE("a run writes the design's files, same seed gives byte-identical outputs, another seed differs",
          "[harness][determinism]") {
  test::TempDir dir("determinism");
  const std::string sc = short_scenario(dir, "det");
  auto run = [&](const std::string& tag, const std::string& seed) {
    const fs::path out = dir.path() / tag;
    const auto [code, err] = cli({"run", sc, "--out", out.string(), "--seed", seed});
    INFO(err);
    REQUIRE(code == 0);
    return out / "det";
  };
  const fs::path a = run("a", "5"), b = run("b", "5"), c = run("c", "6");
  for (const char* f :
       {"metrics.json", "ground_truth.tum", "odometry.tum", "csm.tum", "sensors.clf", "report.md", "per_scan.csv",
        "map.pgm", "map.yaml", "trajectory.png", "translation_error.png", "rotation_error.png", "environment.png"}) {
    INFO(f);
    CHECK(fs::file_size(a / f) > 0);
  }
  // Wall-clock figures (ms per scan, wall_s, timing.csv) are the only thing allowed to differ
  // between equal runs: every other file, byte for byte (metrics.json and report.md with their
  // times masked). Empty when none differs, else the first file that does.
  CHECK(harness::first_output_difference(a.string(), b.string()).empty());
  // The route is tracked on the true pose, so the ground truth is the same for every seed; the
  // sensors and what the variants make of them are not.
  CHECK(test::read_file((a / "odometry.tum").string()) != test::read_file((c / "odometry.tum").string()));
  CHECK(test::read_file((a / "csm.tum").string()) != test::read_file((c / "csm.tum").string()));
  CHECK(test::read_file((a / "sensors.clf").string()) != test::read_file((c / "sensors.clf").string()));
}

namespace {

// metrics.json without its wall-clock figures (the variants' mean_ms_per_scan and
// median_ms_per_scan, a seed's simulation wall_s and source_wall_s): the rest is deterministic.
nlohmann::json without_wall_clock(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json kept = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& key = it.key();
      const bool timed = (key.size() >= 12 && key.compare(key.size() - 12, 12, "_ms_per_scan") == 0) ||
                         (key.size() >= 6 && key.compare(key.size() - 6, 6, "wall_s") == 0);
      if (!timed) kept[key] = without_wall_clock(it.value());
    }
    return kept;
  }
  if (j.is_array())
    for (auto& e : j) e = without_wall_clock(e);
  return j;
}

}  // namespace

TEST_CASE("two hallway processes with the same seed write byte-identical trajectories and per-scan tables",
          "[harness][determinism][slow]") {
  test::TempDir dir("determinism_processes");
  const std::string sc = short_scenario(dir, "det2");
  // The binary itself, once per process: nothing a process holds (a cache, a static, the heap's
  // layout) can carry over from one run to the other, as it could with cli() in one process.
  auto run = [&](const std::string& tag) {
    const fs::path out = dir.path() / tag;
    const std::string command = "\"" + std::string(HALLWAY_BINARY) + "\" run \"" + sc + "\" --out \"" + out.string() +
                                "\" --seed 5 --no-figures --jobs 1 > \"" + dir.file(tag + ".log") + "\" 2>&1";
    const int status = std::system(command.c_str());
    INFO(command << "\n" << test::read_file(dir.file(tag + ".log")));
    REQUIRE(status == 0);
    return out / "det2";
  };
  const fs::path a = run("a"), b = run("b");
  for (const char* f : {"per_scan.csv", "ground_truth.tum", "odometry.tum", "csm.tum", "sensors.clf"}) {
    INFO(f);
    const std::string ta = test::read_file((a / f).string());
    CHECK(ta.size() > 100);
    CHECK(ta == test::read_file((b / f).string()));
  }
  // Every other file but the wall-clock ones (timing.csv, report.md's "ms" and metrics.json's times).
  std::size_t compared = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    if (name == "timing.csv" || name == "report.md" || name == "metrics.json") continue;
    INFO(name);
    REQUIRE(fs::exists(b / name));
    CHECK(test::read_file(e.path().string()) == test::read_file((b / name).string()));
    ++compared;
  }
  CHECK(compared >= 5);
  const nlohmann::json ma = nlohmann::json::parse(test::read_file((a / "metrics.json").string()));
  const nlohmann::json mb = nlohmann::json::parse(test::read_file((b / "metrics.json").string()));
  const nlohmann::json da = without_wall_clock(ma), db = without_wall_clock(mb);
  CHECK(da.dump(1) == db.dump(1));
  // The mask took the times and nothing else: they were there, and the scores still are.
  CHECK(ma.dump().find("median_ms_per_scan") != std::string::npos);
  CHECK(da.dump().find("_ms_per_scan") == std::string::npos);
  CHECK(da.dump().find("wall_s") == std::string::npos);
  CHECK(da.dump().find("rmse_translation_m") != std::string::npos);
}

TEST_CASE("sensors.clf reads as CARMEN readers read it: PARAM block, laser pose = robot pose + mount, ODOM velocities",
          "[harness][clf]") {
  test::TempDir dir("sensors_clf");
  // A mount off the default (0.1, 0, 0) in all three components, so each must come from the config.
  const localizer::Pose2 mount{0.12, -0.03, localizer::deg_to_rad(2.0)};
  const std::string sc = short_scenario(dir, "clf", "lidar: {mount: [0.12, -0.03, 2.0]}\n");
  const auto [code, err] = cli({"run", sc, "--out", dir.file("out"), "--variants", "odometry", "--no-figures"});
  INFO(err);
  REQUIRE(code == 0);
  const fs::path out = dir.path() / "out" / "clf";
  const std::string text = test::read_file((out / "sensors.clf").string());
  const harness::CarmenLog log = harness::read_carmen_log((out / "sensors.clf").string());

  // The PARAM block comes before the first message, one line per name, "PARAM name value ..." as
  // GMapping's CarmenConfiguration and CARMEN's readers take it (offsets m and rad, angles deg).
  REQUIRE(text.find("\nPARAM ") != std::string::npos);
  CHECK(text.find("\nPARAM ") < text.find("\nODOM "));
  CHECK(text.rfind("\nPARAM ") < text.find("\nROBOTLASER1 "));
  const std::map<std::string, double> params{{"robot_frontlaser_offset", mount.x},
                                             {"robot_frontlaser_side_offset", mount.y},
                                             {"robot_frontlaser_angular_offset", mount.theta},
                                             {"laser_front_laser_fov", 270.0},
                                             {"laser_front_laser_resolution", 0.5},
                                             {"robot_front_laser_max", 20.0}};
  for (const auto& [name, value] : params) {
    INFO(name);
    REQUIRE(log.params.count(name) == 1);
    CHECK(std::stod(log.params.at(name)) == Approx(value).margin(1e-6));
  }

  // Every scan: ROBOTLASER1 whose laser pose is the robot pose (the odometry) ⊕ the mount, so the
  // reader's robot_pose⁻¹ ⊕ laser_pose gives the mount back; its beams match the PARAM block.
  REQUIRE(log.scans.size() > 50);
  for (const harness::CarmenScan& s : log.scans) {
    INFO("line " << s.line);
    CHECK(s.type == harness::CarmenMessage::kRobotLaser1);
    CHECK_THAT(s.scan.T_base_laser, test::pose_near(mount, 1e-5, 1e-5));
    CHECK(s.scan.ranges_m.size() == 541);
    CHECK(localizer::rad_to_deg(s.scan.angle_increment_rad) == Approx(0.5));
    CHECK(s.scan.range_max_m == Approx(20.0));
  }

  // ODOM tv and rv against the motion: the first line is 0; integrated over the stamps they give the
  // true path length and turn (ground_truth.tum, at the scans) within the odometry's own error.
  REQUIRE(log.odoms.size() > 100);
  CHECK(log.odoms.front().tv_mps == 0.0);
  CHECK(log.odoms.front().rv_radps == 0.0);
  double distance_m = 0.0, turn_rad = 0.0, tv_max = 0.0;
  for (std::size_t i = 1; i < log.odoms.size(); ++i) {
    const double dt = log.odoms[i].ipc_stamp_s - log.odoms[i - 1].ipc_stamp_s;
    REQUIRE(dt > 0.0);
    distance_m += log.odoms[i].tv_mps * dt;
    turn_rad += log.odoms[i].rv_radps * dt;
    tv_max = std::max(tv_max, log.odoms[i].tv_mps);
  }
  std::vector<double> stamps;
  std::vector<localizer::Pose2> truth;
  harness::read_tum(out / "ground_truth.tum", stamps, truth);
  double true_distance_m = 0.0, true_turn_rad = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    true_distance_m += std::hypot(truth[i].x - truth[i - 1].x, truth[i].y - truth[i - 1].y);
    true_turn_rad += localizer::wrap_angle(truth[i].theta - truth[i - 1].theta);
  }
  REQUIRE(true_distance_m > 3.0);
  CHECK(distance_m == Approx(true_distance_m).epsilon(0.05));
  CHECK(turn_rad == Approx(true_turn_rad).margin(0.1));
  CHECK(tv_max == Approx(0.5).epsilon(0.2));  // the route's speed_mps
}

TEST_CASE("a failed expect bound gives exit 1 and passed: false", "[harness][expect]") {
  test::TempDir dir("expect");
  const std::string sc = short_scenario(dir, "strict", "expect:\n  odometry: {max_rmse_translation_m: 0.000001}\n");
  const auto [code, err] = cli({"run", sc, "--out", dir.file("out"), "--no-figures"});
  CHECK(code == 1);
  const std::string metrics = test::read_file(dir.file("out/strict/metrics.json"));
  CHECK_THAT(metrics, Catch::Contains("\"passed\": false"));
}

TEST_CASE("json output escapes text and writes non-finite numbers as null", "[harness][json]") {
  harness::Json j = harness::Json::object();
  j["a"] = "quote\" and \\ backslash\n";
  j["b"] = std::nan("");
  j["c"] = 0.125;
  CHECK(harness::dump_json(j) ==
        "{\n  \"a\": \"quote\\\" and \\\\ backslash\\n\",\n  \"b\": null,\n  \"c\": 0.125\n}\n");
}

TEST_CASE("json numbers print with 9 significant digits and integral ones as integers", "[harness][json]") {
  harness::Json j = harness::Json::array();
  for (const double v : {1.0 / 3.0, 3.0, -2.5e-7, 123456789.4, 1e300, -0.0}) j.push_back(v);
  j.push_back(std::numeric_limits<double>::infinity());
  j.push_back(std::size_t(42));
  CHECK(harness::dump_json(j) ==
        "[\n  0.333333333,\n  3,\n  -2.5e-07,\n  123456789,\n  1e+300,\n  0,\n  null,\n  42\n]\n");
  // Invalid UTF-8 (a path from the user, say) is replaced, not thrown.
  harness::Json s = harness::Json::object();
  s["path"] = std::string("a\xff") + "b";
  CHECK(harness::dump_json(s) ==
        "{\n  \"path\": \"a\xef\xbf\xbd"
        "b\"\n}\n");
}

TEST_CASE("sweep runs every combination, p = 1 makes csm_linefit equal csm", "[harness][sweep][slow]") {
  test::TempDir dir("sweep");
  const std::string sc = short_scenario(dir, "sw");
  const std::string out = dir.file("sweep.json");
  const auto [code, err] = cli({"sweep", sc, "--set", "localizer.fusion.p=1.0,0.3", "--set", "seed=2,3", "--variants",
                                "csm,csm_linefit", "--out", out});
  INFO(err);
  REQUIRE(code == 0);
  const std::string json = test::read_file(out);
  const std::regex row(
      "\"localizer.fusion.p\": \"([0-9.]+)\",\\s*\"seed\": \"([0-9])\",\\s*\"csm\": \\{\\s*\"rmse_translation_m\": "
      "([0-9.e-]+),[^}]*\\},\\s*\"csm_linefit\": \\{\\s*\"rmse_translation_m\": ([0-9.e-]+)");
  int rows = 0, equal_at_one = 0;
  for (auto it = std::sregex_iterator(json.begin(), json.end(), row); it != std::sregex_iterator(); ++it, ++rows)
    if ((*it)[1] == "1.0") equal_at_one += (*it)[3] == (*it)[4];
  CHECK(rows == 4);
  CHECK(equal_at_one == 2);
  CHECK(cli({"sweep", sc, "--set", "localizer.fusion.q=1"}).first == 2);
  CHECK(cli({"sweep", sc}).first == 2);
  // Keys that name nothing, and one key twice, are usage errors (once a crash, once a silent run).
  for (const char* bad : {".=1,2", "..=1", "localizer..p=1", "localizer.=1", ".seed=1", "se ed=1"}) {
    const auto [bad_code, bad_message] = cli({"sweep", sc, "--set", bad});
    CHECK(bad_code == 2);
    CHECK(bad_message.find("dotted key") != std::string::npos);
  }
  const auto [twice, twice_message] = cli({"sweep", sc, "--set", "seed=1,2", "--set", "seed=3"});
  CHECK(twice == 2);
  CHECK(twice_message.find("given twice") != std::string::npos);
}

TEST_CASE("sweep shards merge into exactly the unsharded sweep and bad shard sets are exit 2 naming the file",
          "[harness][sweep][shard][slow]") {
  test::TempDir dir("sweep_shards");
  const std::string sc = short_scenario(dir, "sh", "seeds: 2\n");
  const std::vector<std::string> grid{"sweep",      sc,
                                      "--set",      "localizer.fusion.p=1.0,0.3",
                                      "--set",      "localizer.fusion.csm_covariance_scale=0.5,2",
                                      "--variants", "csm,csm_linefit",
                                      "--jobs",     "2"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = grid;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  REQUIRE(cli(with({"--out", dir.file("whole.json"), "--figure", dir.file("whole.png")})).first == 0);
  // 4 combinations x 2 seeds = 8 tasks over 3 shards: 3, 3 and 2 tasks.
  std::vector<std::string> merge{"merge"};
  for (const char* k : {"1", "2", "3"}) {
    const std::string part = dir.file(std::string("part") + k + ".json");
    const auto [code, err] = cli(with({"--shard", std::string(k) + "/3", "--out", part}));
    INFO(err);
    REQUIRE(code == 0);
    merge.push_back(part);
  }
  CHECK_THAT(test::read_file(dir.file("part3.json")), Catch::Contains("\"task\": 5") && Catch::Contains("\"task\": 2"));
  CHECK_THAT(test::read_file(dir.file("part3.json")), !Catch::Contains("\"task\": 0,"));
  std::vector<std::string> merged = merge;
  merged.insert(merged.end(), {"--out", dir.file("merged.json"), "--figure", dir.file("merged.png")});
  const auto [code, err] = cli(merged);
  INFO(err);
  REQUIRE(code == 0);
  CHECK(test::read_file(dir.file("merged.json")) == test::read_file(dir.file("whole.json")));
  CHECK(test::read_file(dir.file("merged.png")) == test::read_file(dir.file("whole.png")));
  CHECK(test::read_file(dir.file("whole.png")).size() > 10000);

  // A missing, duplicated, mismatched or foreign shard names the file (or the shard) and writes nothing.
  const auto refused = [&](std::vector<std::string> files, const std::string& named) {
    std::vector<std::string> a{"merge"};
    a.insert(a.end(), files.begin(), files.end());
    a.insert(a.end(), {"--out", dir.file("bad.json")});
    const auto [c, e] = cli(a);
    INFO(e);
    CHECK(c == 2);
    CHECK_THAT(e, Catch::Contains(named));
    CHECK_FALSE(fs::exists(dir.file("bad.json")));
  };
  refused({merge[1], merge[2]}, "shard 3/3 is missing");
  refused({merge[1], merge[2], merge[3], merge[2]}, "duplicated shard 2/3");
  REQUIRE(
      cli({"sweep", sc, "--set", "localizer.fusion.p=1.0,0.4", "--set", "localizer.fusion.csm_covariance_scale=0.5,2",
           "--variants", "csm,csm_linefit", "--shard", "3/3", "--out", dir.file("other3.json")})
          .first == 0);
  refused({merge[1], merge[2], dir.file("other3.json")}, dir.file("other3.json") + ": mismatched shard");
  refused({merge[1], merge[2], dir.file("whole.json")}, dir.file("whole.json") + ": not a sweep shard");
  test::write_file(dir.file("cut.json"), test::read_file(merge[3]).substr(0, 100));
  refused({merge[1], merge[2], dir.file("cut.json")}, dir.file("cut.json") + ": not a readable sweep shard");
  CHECK(cli(with({"--shard", "4/3", "--out", dir.file("x.json")})).first == 2);
  // One shard of one (a one-task job array) is still a shard, and merges alone.
  REQUIRE(cli(with({"--shard", "1/1", "--out", dir.file("only.json")})).first == 0);
  REQUIRE(cli({"merge", dir.file("only.json"), "--out", dir.file("only_merged.json")}).first == 0);
  CHECK(test::read_file(dir.file("only_merged.json")) == test::read_file(dir.file("whole.json")));
  CHECK(cli(with({"--shard", "1/2"})).first == 2);  // a shard without --out would be lost
}

TEST_CASE("one job or three write the same files, times aside: runs, unknown starts and sweeps",
          "[harness][determinism][jobs][slow]") {
  test::TempDir dir("jobs");
  // Every variant (--variants: the short scenario lists its own two, and a key given twice is refused).
  const std::string every = "seeds: 3\n";
  const std::string known = short_scenario(dir, "known", every);
  // Every variant asks the one shared whole-map search for its first fix, at the same time.
  const std::string unknown = short_scenario(dir, "unknown", every + "localizer_start: unknown\n");
  for (const std::string& sc : {known, unknown}) {
    const std::string name = fs::path(sc).stem().string();
    for (const char* jobs : {"1", "3"}) {
      const auto [code, err] = cli({"run", sc, "--out", dir.file(std::string("jobs") + jobs), "--jobs", jobs,
                                    "--variants", "odometry,csm,csm_linefit,icp_ransac,csm_info"});
      INFO(err);
      REQUIRE(code == 0);
    }
    INFO(name);
    CHECK(harness::first_output_difference(dir.file("jobs1/" + name), dir.file("jobs3/" + name)).empty());
  }
  // The function itself notices a difference, but not in a wall-clock figure of report.md: the
  // cost table's times and its last column, the start-up (a loaded machine moved 0.000 to 0.001 s).
  test::write_file(dir.file("jobs1/known/report.md"), "| csm | 0.210 ms | 0.2 ms | 99.00 % | 0.000 s |\n");
  test::write_file(dir.file("jobs3/known/report.md"), "| csm | 0.305 ms | 0.3 ms | 99.00 % | 0.001 s |\n");
  CHECK(harness::first_output_difference(dir.file("jobs1/known"), dir.file("jobs3/known")).empty());
  test::write_file(dir.file("jobs3/known/report.md"), "| csm | 0.305 ms | 0.3 ms | 98.00 % | 0.001 s |\n");
  CHECK(harness::first_output_difference(dir.file("jobs1/known"), dir.file("jobs3/known")) == "report.md");
  test::write_file(dir.file("jobs3/known/report.md"), "| csm | 0.210 ms | 0.2 ms | 99.00 % | 0.000 s |\n");
  test::write_file(dir.file("jobs3/known/csm.tum"), "0 0 0 0 0 0 0 1\n");
  CHECK(harness::first_output_difference(dir.file("jobs1/known"), dir.file("jobs3/known")) == "csm.tum");

  std::string sweeps[2];
  for (int k = 0; k < 2; ++k) {
    const std::string out = dir.file("sweep" + std::to_string(k) + ".json");
    const auto [code, err] = cli({"sweep", known, "--set", "localizer.fusion.p=1.0,0.3", "--seeds", "2", "--variants",
                                  "csm,csm_linefit", "--jobs", k == 0 ? "1" : "3", "--out", out});
    INFO(err);
    REQUIRE(code == 0);
    sweeps[k] = test::read_file(out);
  }
  CHECK(sweeps[0] == sweeps[1]);
  CHECK(cli({"run", known, "--jobs", "0"}).first == 2);
  CHECK(cli({"sweep", known, "--set", "seed=1", "--jobs", "x"}).first == 2);
}

TEST_CASE("bench csm on a scenario that yields no scan is exit 2 naming it, not a crash", "[harness][bench]") {
  test::TempDir dir("bench0");
  const std::string sc = short_scenario(dir, "noscan", "max_duration_s: 1e-9\n");
  const auto [code, message] = cli({"bench", "csm", "--scenario", sc});
  CHECK(code == 2);
  CHECK(message.find("noscan: the scenario yields no scan") != std::string::npos);
}

TEST_CASE("a run that scores no scan fails its bounds as not measured, in JSON, report and JUnit",
          "[harness][expect]") {
  test::TempDir dir("nothing");
  const std::string sc =
      short_scenario(dir, "empty", "max_duration_s: 1e-9\nexpect:\n  csm: {max_rmse_translation_m: 0.5}\n");
  const auto [code, err] = cli({"run", sc, "--out", dir.file("out"), "--no-figures", "--junit", dir.file("junit.xml")});
  INFO(err);
  CHECK(code == 1);  // RMSE 0 over nothing is not a pass
  const nlohmann::json m = nlohmann::json::parse(test::read_file(dir.file("out/empty/metrics.json")));
  CHECK(m["passed"] == false);
  const nlohmann::json& check = m["expect"]["checks"][0];
  CHECK(check["measured"] == false);
  CHECK(check["value"].is_null());
  CHECK_THAT(test::read_file(dir.file("out/empty/report.md")), Catch::Contains("not measured"));
  CHECK_THAT(test::read_file(dir.file("junit.xml")), Catch::Contains("not measured"));
}
