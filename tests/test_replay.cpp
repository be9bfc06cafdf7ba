// Tests of the real-log replay: the map from keyframes, the replay loop and its scores, the
// output folder and its errors, the --expect bounds, and the keyframe-match protocol. The logs are
// synthetic: a robot driving a loop inside a box room, scans cast against the room's walls, the
// odometry in a frame of its own with a slow drift.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "harness/cli.h"
#include "harness/dataset.h"
#include "harness/keyframe_bench.h"
#include "harness/keyframe_map.h"
#include "harness/replay.h"
#include "harness/replay_expect.h"
#include "harness/replay_metrics.h"
#include "localizer/likelihood_field.h"
#include "sim/config_error.h"
#include "cli_support.h"
#include "test_support.h"

using namespace hallway;
namespace fs = std::filesystem;
using localizer::Pose2;

namespace {

// The room: walls on x = 0 and x = 8, y = 0 and y = 5 (metres), seen from inside.
constexpr double kRoomX = 8.0, kRoomY = 5.0;

// Range from p along bearing a (map frame) to the first wall of the room.
double cast_in_room(const Pose2& p, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = 1e9;
  if (dx > 1e-12) t = std::min(t, (kRoomX - p.x) / dx);
  if (dx < -1e-12) t = std::min(t, -p.x / dx);
  if (dy > 1e-12) t = std::min(t, (kRoomY - p.y) / dy);
  if (dy < -1e-12) t = std::min(t, -p.y / dy);
  return t;
}

std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// The true poses: one lap of an ellipse around the room's centre, heading along the path.
std::vector<Pose2> loop_poses(int n) {
  std::vector<Pose2> poses;
  for (int i = 0; i < n; ++i) {
    const double s = 2.0 * localizer::kPi * i / n;
    poses.push_back({4.0 + 2.5 * std::cos(s), 2.5 + 1.2 * std::sin(s), localizer::wrap_angle(s + localizer::kPi / 2)});
  }
  return poses;
}

// Odometry: the truth seen from another frame, with a drift that grows along the log.
Pose2 odometry_of(const Pose2& truth, int i) {
  const Pose2 T_odom_map{1.0, -2.0, 0.7};
  return T_odom_map * truth * Pose2{0.002 * i, -0.001 * i, 0.0004 * i};
}

// A FLASER line at the true pose, CARMEN's convention: from -90 deg, 180 beams 1 deg apart or 361
// beams 0.5 deg apart.
std::string flaser(const Pose2& truth, const Pose2& odom, double stamp, int beams) {
  const double step_deg = beams == 180 ? 1.0 : 0.5;
  std::string line = "FLASER " + std::to_string(beams);
  for (int b = 0; b < beams; ++b)
    line += " " + fixed(cast_in_room(truth, truth.theta + localizer::deg_to_rad(b * step_deg - 90.0)), 2);
  for (int k = 0; k < 2; ++k) line += " " + fixed(odom.x, 6) + " " + fixed(odom.y, 6) + " " + fixed(odom.theta, 6);
  return line + " " + fixed(stamp, 6) + " bag 0\n";
}

struct RoomLog {
  std::string folder;
  std::vector<Pose2> truth;
  std::size_t keyframes = 0;
};

// Writes room/room.clf, room.relations (consecutive keyframes and a few long ones) and
// room.keyframes.txt (every 4th scan from scan 2, at the true pose) into dir.
RoomLog write_room_dataset(const test::TempDir& dir, int scans = 120, int beams = 180) {
  RoomLog room;
  room.folder = dir.file("room");
  fs::create_directories(room.folder);
  room.truth = loop_poses(scans);
  auto stamp = [](int i) { return 10.0 + 0.2 * i; };
  std::string clf = "# synthetic box room\n", kf = "# keyframes\n# t index x y theta ox oy otheta\n", rel;
  std::vector<int> kf_scans;
  for (int i = 0; i < scans; ++i) {
    clf += "ODOM " + fixed(odometry_of(room.truth[i], i).x, 6) + " 0 0 0 0 0 " + fixed(stamp(i) - 0.01, 6) + " bag 0\n";
    clf += flaser(room.truth[i], odometry_of(room.truth[i], i), stamp(i), beams);
    if (i >= 2 && (i - 2) % 4 == 0) kf_scans.push_back(i);
  }
  for (const int i : kf_scans) {
    const Pose2& p = room.truth[i];
    const std::string pose = fixed(p.x, 6) + " " + fixed(p.y, 6) + " " + fixed(p.theta, 6);
    kf += fixed(stamp(i), 6) + " " + std::to_string(i) + " " + pose + " " + pose + "\n";
  }
  auto relation = [&](int a, int b) {
    const Pose2 d = localizer::between(room.truth[a], room.truth[b]);
    rel += fixed(stamp(a), 6) + " " + fixed(stamp(b), 6) + " " + fixed(d.x, 6) + " " + fixed(d.y, 6) + " 0 0 0 " +
           fixed(d.theta, 6) + "\n";
  };
  for (std::size_t k = 1; k < kf_scans.size(); ++k) relation(kf_scans[k - 1], kf_scans[k]);
  relation(0, scans / 2);  // reaches before the first keyframe: excluded from the score
  relation(kf_scans.front(), kf_scans.back());
  test::write_file(room.folder + "/room.clf", clf);
  test::write_file(room.folder + "/room.relations", rel);
  test::write_file(room.folder + "/room.keyframes.txt", kf);
  room.keyframes = kf_scans.size();
  return room;
}

using test::cli;

std::uint8_t cell_at(const localizer::OccupancyGrid& g, double x, double y) {
  const Eigen::Vector2i c = g.cell_of({x, y});
  return g.inside(c.x(), c.y()) ? g.at(c.x(), c.y()) : localizer::kUnknown;
}

}  // namespace

TEST_CASE("map from keyframes: a box room log gives walls in the wall cells and free space inside", "[replay][map]") {
  test::TempDir dir("replay_map");
  const RoomLog room = write_room_dataset(dir);
  const harness::Dataset d = harness::load_dataset(room.folder);
  const harness::KeyframeSplit split = harness::split_keyframes(d.keyframes);
  REQUIRE(split.map.size() == (room.keyframes + 1) / 2);
  REQUIRE(split.held_out.size() == room.keyframes / 2);
  CHECK(split.held_out_numbers.front() == 1);
  const localizer::OccupancyGrid grid = harness::keyframe_map(d.log, split.map);
  CHECK(grid.resolution_m == 0.05);
  // Every occupied cell lies on a wall (its centre within one cell of a wall line).
  std::size_t occupied = 0, off_wall = 0;
  for (int iy = 0; iy < grid.height; ++iy)
    for (int ix = 0; ix < grid.width; ++ix) {
      if (grid.at(ix, iy) != localizer::kOccupied) continue;
      ++occupied;
      const Eigen::Vector2d c = grid.center_of(ix, iy);
      const double to_wall = std::min(std::min(std::abs(c.x()), std::abs(c.x() - kRoomX)),
                                      std::min(std::abs(c.y()), std::abs(c.y() - kRoomY)));
      off_wall += to_wall > 0.05 + 1e-9 ? 1 : 0;
    }
  CHECK(occupied > 200);
  CHECK(off_wall == 0);
  // The walls are there: the cells under points 0.25 m apart along every wall are occupied (1 deg
  // beams at grazing incidence leave a rare gap), cells 0.25 m inside are free, nothing beyond a
  // wall is known.
  int wall = 0, wall_occupied = 0;
  for (double t = 0.5; t <= 4.5; t += 0.25) {
    for (const auto& [x, y] : {std::pair{0.0, t}, {kRoomX, t}, {1.5 * t, 0.0}, {1.5 * t, kRoomY}}) {
      ++wall;
      wall_occupied += cell_at(grid, x, y) == localizer::kOccupied ? 1 : 0;
    }
    CHECK(cell_at(grid, 0.25, t) == localizer::kFree);
    CHECK(cell_at(grid, kRoomX - 0.25, t) == localizer::kFree);
    CHECK(cell_at(grid, 1.5 * t, 0.25) == localizer::kFree);
    CHECK(cell_at(grid, 1.5 * t, kRoomY - 0.25) == localizer::kFree);
    CHECK(cell_at(grid, -0.3, t) == localizer::kUnknown);
    CHECK(cell_at(grid, kRoomX + 0.3, t) == localizer::kUnknown);
  }
  CHECK(wall_occupied >= 0.95 * wall);
  CHECK(cell_at(grid, kRoomX / 2, kRoomY / 2) == localizer::kFree);
}

TEST_CASE("replay starts at the first keyframe in its frame and csm follows the room within a few cm",
          "[replay][loop]") {
  const int beams = GENERATE(180, 361);
  INFO(beams << " beams");
  test::TempDir dir("replay_loop");
  const RoomLog room = write_room_dataset(dir, 120, beams);
  const harness::Dataset d = harness::load_dataset(room.folder);
  const harness::KeyframeSplit split = harness::split_keyframes(d.keyframes);
  const localizer::OccupancyGrid grid = harness::keyframe_map(d.log, split.map);
  const localizer::LikelihoodField field = localizer::make_likelihood_field(grid, {});
  const harness::ReplayStart start{d.keyframes.front().scan_index, d.keyframes.front().pose};
  const harness::RunRecord run = harness::replay_log(d.log, start, {"odometry", "csm"}, {}, field);
  REQUIRE(run.first_scan == 2);
  REQUIRE(run.stamps_s.size() == room.truth.size() - 2);
  REQUIRE(run.variants.size() == 2);
  // Dead reckoning starts on the keyframe's pose (map frame, not the odometry frame) and drifts.
  CHECK(test::pose_near(run.variants[0].scans.front().estimate.pose, room.truth[2], 1e-6, 1e-6));
  CHECK_FALSE(test::pose_near(run.variants[0].scans.back().estimate.pose, room.truth.back(), 0.1, 0.05));
  for (std::size_t i = 0; i < run.stamps_s.size(); ++i) {
    INFO("scan " << i + 2);
    CHECK(test::pose_near(run.variants[1].scans[i].estimate.pose, room.truth[i + 2], 0.05, 0.02));
  }

  const harness::ReplayScore score = harness::score_replay(run, split.held_out, d.relations);
  CHECK(score.held_out == split.held_out.size());
  CHECK(score.relations_excluded == 1);
  CHECK(score.relations_scored == d.relations.size() - 1);
  const auto& csm = score.variants.at("csm");
  const auto& odo = score.variants.at("odometry");
  CHECK(csm.ape.count == split.held_out.size());
  CHECK(csm.ape.rmse_translation_m < 0.03);
  CHECK(csm.relations.translation_mean_m < 0.03);
  CHECK(csm.matching_rate > 0.9);
  CHECK(odo.ape.rmse_translation_m > 5 * csm.ape.rmse_translation_m);
  REQUIRE(odo.eq13_translation_percent);
  CHECK(*csm.eq13_translation_percent == Approx(100.0));
  CHECK(*odo.eq13_translation_percent > 500.0);
  CHECK(harness::replay_metric(csm, "relations_count") == double(score.relations_scored));
}

TEST_CASE("hallway replay writes the design's outputs, figures included", "[replay][cli]") {
  test::TempDir dir("replay_cli");
  const RoomLog room = write_room_dataset(dir, 60);
  const fs::path out = dir.path() / "out";
  const auto [code, err] = cli({"replay", room.folder, "--out", out.string(), "--variants", "odometry,csm"});
  INFO(err);
  REQUIRE(code == 0);
  const fs::path r = out / "room";
  for (const char* f : {"metrics.json", "report.md", "csm.tum", "odometry.tum", "csm.clf", "odometry.clf",
                        "reference.tum", "keyframes.csv", "per_scan.csv", "timing.csv", "map.pgm", "map.yaml",
                        "trajectory.png", "translation_error.png", "rotation_error.png"}) {
    INFO(f);
    CHECK(fs::exists(r / f));
  }
  const std::string metrics = test::read_file((r / "metrics.json").string());
  for (const char* key :
       {"\"ape_rmse_translation_m\"", "\"ape_rmse_rotation_deg\"", "\"relations\": {", "\"translation_mean_m\"",
        "\"translation_std_m\"", "\"translation_sq_mean_m2\"", "\"rotation_mean_deg\"", "\"rotation_std_deg\"",
        "\"rotation_sq_mean_deg2\"", "\"median_ms_per_scan\"", "\"mean_ms_per_scan\"", "\"matching_rate\"",
        "\"skipped_lines\": 0", "\"passed\": true"}) {
    CHECK_THAT(metrics, Catch::Contains(key));
  }
  // The estimate log reads back: one ROBOTLASER1 per replayed scan, the estimate as its pose.
  const harness::CarmenLog clf = harness::read_carmen_log((r / "csm.clf").string());
  REQUIRE(clf.scans.size() == 58);
  CHECK(clf.scans.front().type == harness::CarmenMessage::kRobotLaser1);
  CHECK(test::pose_near(clf.scans.front().odom, room.truth[2], 0.03, 0.02));
  CHECK(clf.scans.front().ipc_stamp_s == 10.4);
  // Figures are redrawn from the folder's files alone.
  const auto [redraw, redraw_err] = cli({"figures", r.string()});
  INFO(redraw_err);
  CHECK(redraw == 0);
  // A second replay gives the same files, but for the wall-clock figures.
  const fs::path again = dir.path() / "again";
  REQUIRE(cli({"replay", room.folder, "--out", again.string(), "--variants", "odometry,csm", "--no-figures"}).first ==
          0);
  for (const char* f : {"csm.tum", "csm.clf", "odometry.tum", "per_scan.csv", "keyframes.csv", "map.pgm"}) {
    INFO(f);
    CHECK(test::read_file((r / f).string()) == test::read_file((again / "room" / f).string()));
  }
}

TEST_CASE("a bad dataset folder gives exit 2 naming file and line, and writes nothing", "[replay][cli][errors]") {
  test::TempDir dir("replay_bad");
  const RoomLog room = write_room_dataset(dir, 40);
  const fs::path out = dir.path() / "out";
  SECTION("a malformed keyframe line") {
    test::write_file(room.folder + "/room.keyframes.txt", "# a\n# b\n10.4 2 1.0 2.0\n");
    const auto [code, err] = cli({"replay", room.folder, "--out", out.string(), "--no-figures"});
    CHECK(code == 2);
    CHECK_THAT(err, Catch::Contains("room.keyframes.txt:3"));
  }
  SECTION("a missing relations file") {
    fs::remove(room.folder + "/room.relations");
    const auto [code, err] = cli({"replay", room.folder, "--out", out.string(), "--no-figures"});
    CHECK(code == 2);
    CHECK_THAT(err, Catch::Contains("*.relations"));
  }
  SECTION("a malformed log line: exit 2, or skipped and counted with --skip-bad-lines") {
    std::string clf = test::read_file(room.folder + "/room.clf");
    clf.insert(clf.find("FLASER"), "FLASER 180 1.0 2.0\n");
    test::write_file(room.folder + "/room.clf", clf);
    const auto [code, err] = cli({"replay", room.folder, "--out", out.string(), "--no-figures"});
    CHECK(code == 2);
    CHECK_THAT(err, Catch::Contains("room.clf:3"));
    CHECK_FALSE(fs::exists(out / "room"));
    const auto [skip_code, skip_err] =
        cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--skip-bad-lines", "--variants", "csm"});
    INFO(skip_err);
    CHECK(skip_code == 0);
    CHECK_THAT(test::read_file((out / "room/metrics.json").string()), Catch::Contains("\"skipped_lines\": 1"));
    return;
  }
  CHECK((!fs::exists(out) || fs::is_empty(out)));
}

TEST_CASE("replay expect bounds: a failed bound gives exit 1, a bad file exit 2 naming the key", "[replay][expect]") {
  test::TempDir dir("replay_expect");
  const RoomLog room = write_room_dataset(dir, 40);
  const fs::path out = dir.path() / "out";
  const std::string strict = dir.file("strict.yaml"), loose = dir.file("loose.yaml"), bad = dir.file("bad.yaml");
  test::write_file(strict, "dataset: room\nmargin: test\ncsm:\n  max_ape_rmse_translation_m: 0.000001\n");
  test::write_file(loose,
                   "csm:\n  max_relations_translation_mean_m: 0.05\n  min_matching_rate: 0.5\n"
                   "csm_info:\n  max_ape_rmse_translation_m: 0.1\n");
  test::write_file(bad, "csm:\n  max_ape_rmse_translation: 0.1\n");
  auto replay = [&](const std::string& expect) {
    return cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--variants", "csm", "--expect", expect});
  };
  CHECK(replay(strict).first == 1);
  CHECK_THAT(test::read_file((out / "room/metrics.json").string()), Catch::Contains("\"passed\": false"));
  CHECK(replay(loose).first == 0);  // the csm_info bound is skipped: that variant did not run
  const auto [code, err] = replay(bad);
  CHECK(code == 2);
  CHECK_THAT(err, Catch::Contains("bad.yaml:2") && Catch::Contains("max_ape_rmse_translation"));
  test::write_file(bad, "dataset: aces\n");
  CHECK(replay(bad).first == 2);

  const harness::ReplayExpectations e = harness::load_replay_expect(loose);
  REQUIRE(e.bounds.size() == 3);
  CHECK(e.bounds[1].metric == "matching_rate");
  CHECK_FALSE(e.bounds[1].at_most);
}

TEST_CASE("keyframe protocol: queries from odd keyframes, prediction and csm rows, the protocol's JSON",
          "[replay][bench]") {
  test::TempDir dir("replay_bench");
  const RoomLog room = write_room_dataset(dir);
  const harness::Dataset d = harness::load_dataset(room.folder);
  const auto queries = harness::keyframe_queries(d);
  REQUIRE(queries.size() == room.keyframes / 2);
  // pred = C(k-1) ⊕ (O(k-1)⁻¹ ⊕ O(k)): the odometry drift between two keyframes only.
  CHECK(queries.front().keyframe == 1);
  CHECK(test::pose_near(queries.front().predicted, queries.front().reference, 0.02, 0.01));
  CHECK_FALSE(test::pose_near(queries.front().predicted, queries.front().reference, 1e-4, 1e-4));

  harness::KeyframeBenchConfig config;
  config.matchers = {"csm", "icp"};
  config.repeat = 1;
  const harness::KeyframeBenchResult r = harness::run_keyframe_bench(d, config);
  REQUIRE(r.rows.size() == 3);
  CHECK(r.rows[0].name == "csm");
  CHECK(r.rows[0].score.success_rate == 1.0);
  CHECK(r.rows[0].score.translation_rmse_m < 0.03);
  CHECK(r.rows[0].median_ms_per_match);
  CHECK(r.rows[0].precompute_ms);
  CHECK(r.rows[2].name == "prediction");
  CHECK_FALSE(r.rows[2].median_ms_per_match);
  const std::string json = harness::keyframe_bench_json(r).dump();
  for (const char* key :
       {"\"dataset\": \"room\"", "\"queries\": ", "\"matchers\": {", "\"prediction\": {", "\"success_rate\"",
        "\"translation_median_m\"", "\"translation_rmse_m\"", "\"rotation_median_deg\"", "\"rotation_rmse_deg\"",
        "\"median_ms_per_match\"", "\"mean_ms_per_match\"", "\"precompute_ms\""})
    CHECK_THAT(json, Catch::Contains(key));

  const fs::path out = dir.path() / "kf.json";
  const auto [code, err] =
      cli({"bench", "keyframes", room.folder, "--matchers", "csm", "--repeat", "1", "--out", out.string()});
  INFO(err);
  CHECK(code == 0);
  CHECK_THAT(test::read_file(out.string()), Catch::Contains("\"csm\": {"));
  CHECK(cli({"bench", "keyframes", "--help"}).first == 0);
  CHECK(cli({"replay", "--help"}).first == 0);
  CHECK(cli({"bench", "keyframes", room.folder, "--matchers", "nope"}).first == 2);
}
