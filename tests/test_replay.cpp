// Tests of the real-log replay: the map from keyframes, the replay loop and its scores, the
// output folder and its errors, the --expect bounds, and the keyframe-match protocol. The logs are
// synthetic: a robot driving a loop inside a box room, scans cast against the room's walls, the
// odometry in a frame of its own with a slow drift.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "cli_support.h"
#include "config/config_error.h"
#include "harness/app/cli.h"
#include "harness/bench/keyframe_bench.h"
#include "harness/eval/replay_expect.h"
#include "harness/eval/replay_metrics.h"
#include "harness/formats/dataset.h"
#include "harness/formats/trajectory_io.h"
#include "harness/replay/keyframe_map.h"
#include "harness/replay/replay.h"
#include "harness/run/localizer_settings.h"
#include "localizer/likelihood_field.h"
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
  const harness::RunRecord run = harness::replay_log(d.log, start, {"odometry", "csm"}, {}, {field});
  REQUIRE(run.first_scan == 2);
  REQUIRE(run.stamps_s.size() == room.truth.size() - 2);
  REQUIRE(run.variants.size() == 2);
  // Dead reckoning starts on the keyframe's pose (map frame, not the odometry frame) and drifts.
  CHECK_THAT(run.variants[0].scans.front().estimate.pose, test::pose_near(room.truth[2], 1e-6, 1e-6));
  CHECK_THAT(run.variants[0].scans.back().estimate.pose, !test::pose_near(room.truth.back(), 0.1, 0.05));
  for (std::size_t i = 0; i < run.stamps_s.size(); ++i) {
    INFO("scan " << i + 2);
    CHECK_THAT(run.variants[1].scans[i].estimate.pose, test::pose_near(room.truth[i + 2], 0.05, 0.02));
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
  CHECK_THAT(clf.scans.front().odom, test::pose_near(room.truth[2], 0.03, 0.02));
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

TEST_CASE("TUM rows are sorted by stamp, stably, each with its own pose", "[replay][tum]") {
  const std::string text = harness::tum_text({3.0, 1.0, 2.0, 1.0}, {{3, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1.5, 0, 0}});
  CHECK(text ==
        "# t x y z qx qy qz qw\n"
        "1.000000 1.000000 0.000000 0 0 0 0.000000000 1.000000000\n"
        "1.000000 1.500000 0.000000 0 0 0 0.000000000 1.000000000\n"
        "2.000000 2.000000 0.000000 0 0 0 0.000000000 1.000000000\n"
        "3.000000 3.000000 0.000000 0 0 0 0.000000000 1.000000000\n");
}

TEST_CASE("a log with a backward stamp: TUM files in stamp order, the CARMEN log and relations in file order",
          "[replay][cli][tum]") {
  test::TempDir dir("replay_backward");
  const RoomLog room = write_room_dataset(dir, 60);
  // Scan 7 (11.4 s, neither a keyframe nor in a relation) stamped before scan 6 (11.2 s), as
  // Intel's are.
  std::string clf = test::read_file(room.folder + "/room.clf");
  const std::size_t at = clf.find(" 11.400000 bag 0\n");
  REQUIRE(at != std::string::npos);
  clf.replace(at, 10, " 11.050000");
  test::write_file(room.folder + "/room.clf", clf);
  const fs::path out = dir.path() / "out";
  const auto [code, err] =
      cli({"replay", room.folder, "--out", out.string(), "--variants", "odometry,csm", "--no-figures"});
  INFO(err);
  REQUIRE(code == 0);
  const fs::path r = out / "room";
  CHECK_THAT(test::read_file((r / "metrics.json").string()), Catch::Contains("\"backward_stamps\": 1"));

  // TUM readers expect increasing stamps: every TUM file is sorted, and the moved row keeps its pose.
  for (const char* f : {"csm.tum", "odometry.tum", "reference.tum"}) {
    INFO(f);
    std::vector<double> stamps;
    std::vector<Pose2> poses;
    harness::read_tum(r / f, stamps, poses);
    REQUIRE(!stamps.empty());
    CHECK(std::is_sorted(stamps.begin(), stamps.end()));
  }
  std::vector<double> stamps;
  std::vector<Pose2> poses;
  harness::read_tum(r / "csm.tum", stamps, poses);
  REQUIRE(stamps.size() == 58);
  const auto moved = std::find(stamps.begin(), stamps.end(), 11.05);
  REQUIRE(moved != stamps.end());
  CHECK(moved - stamps.begin() == 4);  // scans 2..5, then scan 7 (11.05 s), then scan 6 (11.2 s)
  CHECK_THAT(poses[std::size_t(moved - stamps.begin())], test::pose_near(room.truth[7], 0.05, 0.02));

  // The CARMEN log keeps the log's file order, and says so; the mount is zero, and it says that too.
  const std::string estimate = test::read_file((r / "csm.clf").string());
  CHECK_THAT(estimate, Catch::Contains("in the log's file order"));
  CHECK_THAT(estimate, Catch::Contains("mount zero"));
  const harness::CarmenLog csm = harness::read_carmen_log((r / "csm.clf").string());
  REQUIRE(csm.scans.size() == 58);
  CHECK(csm.backward_stamps == 1);
  CHECK(csm.scans[5].ipc_stamp_s == 11.05);
  for (const harness::CarmenScan& s : csm.scans) CHECK_THAT(s.scan.T_base_laser, test::pose_near(Pose2{}, 1e-9, 1e-9));

  // relations_scored.relations: the input's relations the replay scored (all but the one reaching
  // scan 0, before the first keyframe), in the input's format and order.
  const std::vector<harness::RelationLine> input = harness::read_relations(room.folder + "/room.relations");
  const std::vector<harness::RelationLine> scored =
      harness::read_relations((r / "relations_scored.relations").string());
  std::vector<harness::RelationLine> expected;
  for (const auto& l : input)
    if (l.stamp1_s != 10.0) expected.push_back(l);
  REQUIRE(expected.size() == input.size() - 1);
  REQUIRE(scored.size() == expected.size());
  for (std::size_t i = 0; i < scored.size(); ++i) {
    INFO("relation " << i);
    CHECK(scored[i].stamp1_s == expected[i].stamp1_s);
    CHECK(scored[i].stamp2_s == expected[i].stamp2_s);
    CHECK_THAT(scored[i].T_1_2, test::pose_near(expected[i].T_1_2, 0.0, 0.0));
  }
  CHECK_THAT(test::read_file((r / "metrics.json").string()),
             Catch::Contains("\"relations_scored\": " + std::to_string(scored.size())));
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
  CHECK_THAT(queries.front().predicted, test::pose_near(queries.front().reference, 0.02, 0.01));
  CHECK_THAT(queries.front().predicted, !test::pose_near(queries.front().reference, 1e-4, 1e-4));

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
  const std::string json = harness::dump_json(harness::keyframe_bench_json(r));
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

// ---- --set KEY=VALUE and the key table (localizer_settings.h) ----

namespace {

// The value a key's example reads back as.
harness::SettingValue parsed_example(const harness::SettingValue& like, const std::string& text) {
  if (std::holds_alternative<bool>(like)) return text == "true";
  if (std::holds_alternative<double>(like)) return std::stod(text);
  return text;
}

bool same_value(const harness::SettingValue& a, const harness::SettingValue& b) {
  if (a.index() != b.index()) return false;
  if (const double* x = std::get_if<double>(&a)) return std::abs(*x - std::get<double>(b)) <= 1e-9 * std::abs(*x);
  return a == b;
}

std::string config_error(const std::vector<std::string>& sets) {
  try {
    harness::apply_localizer_settings(sets, {});
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// The keys the reader allows in `localizer.<section>` (section empty: the block itself), from
// its unknown-key message.
std::vector<std::string> allowed_keys(const std::string& section) {
  const std::string probe = "localizer." + (section.empty() ? "" : section + ".") + "no_such_key=1";
  const std::string message = config_error({probe});
  const std::string marker = "allowed here: ";
  const std::size_t at = message.find(marker);
  if (at == std::string::npos) return {};
  std::vector<std::string> keys;
  std::stringstream s(message.substr(at + marker.size()));
  for (std::string k; std::getline(s, k, ',');) keys.push_back(k.substr(k.find_first_not_of(' ')));
  return keys;
}

}  // namespace

TEST_CASE("every key of the key table is accepted by --set and reads back what was set", "[settings]") {
  const harness::LocalizerBlock defaults;
  REQUIRE(harness::localizer_keys().size() > 40);
  for (const harness::LocalizerKey& k : harness::localizer_keys()) {
    INFO(k.key << "=" << k.example);
    const harness::SettingValue before = k.get(defaults);
    const harness::LocalizerBlock set = harness::apply_localizer_settings({k.key + "=" + k.example}, defaults);
    const harness::SettingValue after = k.get(set);
    CHECK(same_value(after, parsed_example(before, k.example)));
    CHECK_FALSE(same_value(after, before));  // the example does change the setting
    // The written form reads back too (what metrics.json records can be given to --set).
    const harness::LocalizerBlock again =
        harness::apply_localizer_settings({k.key + "=" + harness::setting_text(after)}, defaults);
    CHECK(same_value(k.get(again), after));
  }
}

TEST_CASE("every key the --set reader accepts has a row in the key table", "[settings]") {
  std::set<std::string> rows;
  for (const auto& k : harness::localizer_keys()) rows.insert(k.key);
  const std::vector<std::string> top = allowed_keys("");
  REQUIRE(top.size() >= 9);
  std::size_t leaves = 0;
  for (const std::string& key : top) {
    const std::string full = "localizer." + key;
    const bool section =
        std::any_of(rows.begin(), rows.end(), [&](const std::string& r) { return r.rfind(full + ".", 0) == 0; });
    if (!section) {
      INFO(full << " is read by read_localizer but has no row in localizer_keys()");
      CHECK(rows.count(full) == 1);
      ++leaves;
      continue;
    }
    for (const std::string& leaf : allowed_keys(key)) {
      INFO("localizer." << key << "." << leaf << " is read but has no row in localizer_keys()");
      CHECK(rows.count(full + "." + leaf) == 1);
      ++leaves;
    }
  }
  CHECK(leaves == rows.size());  // and no row names a key the reader does not read
}

TEST_CASE("settings given with --set convert degrees, apply in order and names option, key and what is allowed",
          "[settings]") {
  harness::LocalizerBlock b = harness::apply_localizer_settings(
      {"localizer.csm.angular_window_deg=10", "localizer.fusion.p=0.5", "localizer.fusion.p=0.7",
       "localizer.map_resolution_m=0.1", "localizer.environment.pairing=longest"},
      {});
  CHECK(b.config.csm.angular_window_rad == Approx(localizer::deg_to_rad(10.0)));
  CHECK(b.config.fusion.p == 0.7);
  CHECK(b.map_resolution_m == 0.1);
  CHECK(b.config.environment.pairing == localizer::LinePairing::kLongestAndNeighbours);
  // A later --set keeps what an earlier one set in the same sub-map.
  b = harness::apply_localizer_settings({"localizer.environment.d_m=0.4"}, b);
  CHECK(b.config.environment.pairing == localizer::LinePairing::kLongestAndNeighbours);
  CHECK(b.config.csm.angular_window_rad == Approx(localizer::deg_to_rad(10.0)));

  CHECK(config_error({"localizer.csm.linear_window_m=9"}) ==
        "option --set localizer.csm.linear_window_m=9: key 'localizer.csm.linear_window_m': expected a number in "
        "[0, 5], got 9");
  CHECK_THAT(config_error({"localizer.csm.linear_window=0.4"}),
             Catch::StartsWith("option --set localizer.csm.linear_window=0.4: key 'localizer.csm.linear_window': "
                               "unknown key; allowed here: ") &&
                 Catch::Contains("linear_window_m"));
  CHECK_THAT(config_error({"localizer.environment.pairing=best"}),
             Catch::Contains("key 'localizer.environment.pairing': expected one of adjacent, longest, got 'best'"));
  CHECK_THAT(config_error({"localizer.fusion.p"}), Catch::Contains("expected KEY=VALUE"));
  CHECK_THAT(config_error({"csm.linear_window_m=0.4"}), Catch::Contains("start with 'localizer.'"));
  CHECK_THAT(config_error({"localizer.csm=0.4"}), Catch::Contains("key 'localizer.csm': expected a map"));
  CHECK_THAT(config_error({"localizer.csm..x=1"}), Catch::Contains("empty name"));
}

TEST_CASE("replay and bench keyframes take --set, a bad one is exit 2 naming it, the JSON records every key",
          "[settings][cli]") {
  test::TempDir dir("replay_set");
  const RoomLog room = write_room_dataset(dir, 40);
  const fs::path out = dir.path() / "out";
  const auto [code, err] =
      cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--variants", "csm", "--set",
           "localizer.csm.linear_window_m=0.4", "--set", "localizer.csm.angular_window_deg=10"});
  INFO(err);
  REQUIRE(code == 0);
  const std::string metrics = test::read_file((out / "room/metrics.json").string());
  CHECK_THAT(metrics, Catch::Contains("\"localizer.csm.linear_window_m\": 0.4,") &&
                          Catch::Contains("\"localizer.csm.angular_window_deg\": 10,") &&
                          Catch::Contains("\"faults\": {") && Catch::Contains("\"any\": false"));
  for (const auto& k : harness::localizer_keys()) CHECK_THAT(metrics, Catch::Contains("\"" + k.key + "\": "));

  const auto [bad, bad_err] =
      cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--set", "localizer.csm.linear_window_m=-1"});
  CHECK(bad == 2);
  CHECK_THAT(bad_err, Catch::Contains("option --set localizer.csm.linear_window_m=-1") &&
                          Catch::Contains("expected a number in [0, 5]"));

  const fs::path json = dir.path() / "kf.json";
  const auto [kf, kf_err] = cli({"bench", "keyframes", room.folder, "--matchers", "csm", "--repeat", "1", "--out",
                                 json.string(), "--set", "localizer.csm.linear_window_m=0.2"});
  INFO(kf_err);
  CHECK(kf == 0);
  const std::string bench = test::read_file(json.string());
  CHECK_THAT(bench, Catch::Contains("\"localizer_config\": {") &&
                        Catch::Contains("\"localizer.csm.linear_window_m\": 0.2,") &&
                        Catch::Contains("\"localizer.csm.angular_window_deg\": 15,"));  // the protocol's window
  CHECK(cli({"bench", "keyframes", room.folder, "--set", "localizer.nope=1"}).first == 2);
}

// ---- Faults on a replay (log_faults.h) ----

TEST_CASE("a replay with --every scores only the replayed keyframes and relations and says which scans ran",
          "[faults][cli]") {
  test::TempDir dir("replay_every");
  const RoomLog room = write_room_dataset(dir, 60);  // keyframes at scans 2, 6, 10, ...: every 4th
  const fs::path out = dir.path() / "out";
  const auto [code, err] = cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--variants",
                                "odometry,csm", "--every", "8", "--beam-dropout", "0.2", "--fault-seed", "3"});
  INFO(err);
  REQUIRE(code == 0);
  const std::string metrics = test::read_file((out / "room/metrics.json").string());
  // From scan 2, every 8th scan: 2, 10, 18, ...; the held-out keyframes (6, 14, 22, ...) all
  // dropped; of the relations, only the first keyframe to the last (2 -> 58) is not replayed.
  CHECK_THAT(metrics, Catch::Contains("\"scans\": 8,") && Catch::Contains("\"every\": 8,") &&
                          Catch::Contains("\"beam_dropout\": 0.2,") && Catch::Contains("\"fault_seed\": 3,") &&
                          Catch::Contains("\"any\": true") && Catch::Contains("\"ape_count\": 0"));
  const std::string per_scan = test::read_file((out / "room/per_scan.csv").string());
  CHECK_THAT(per_scan, Catch::Contains("\n2,10.4") && Catch::Contains("\n10,12.0") && Catch::Contains("\n58,21.6"));
  CHECK_THAT(test::read_file((out / "room/timing.csv").string()), Catch::Contains("\n18,"));

  // --every 4 keeps every keyframe's scan: every held-out keyframe is scored.
  const auto [code4, err4] = cli({"replay", room.folder, "--out", out.string(), "--no-figures", "--variants", "csm",
                                  "--every", "4", "--start-offset", "0.05,-0.05,1", "--odometry-bias", "0.02"});
  INFO(err4);
  REQUIRE(code4 == 0);
  const std::string m4 = test::read_file((out / "room/metrics.json").string());
  CHECK_THAT(m4, Catch::Contains("\"ape_count\": " + std::to_string(room.keyframes / 2)) &&
                     Catch::Contains("\"odometry_bias\": 0.02,") && Catch::Contains("\"start_offset\": [") &&
                     Catch::Contains("\"range_max_m\": null"));
}

TEST_CASE("fault options out of range are exit 2 naming the option and the range", "[faults][cli]") {
  test::TempDir dir("replay_fault_args");
  const RoomLog room = write_room_dataset(dir, 20);
  const auto replay = [&](const std::string& option, const std::string& value) {
    return cli({"replay", room.folder, "--out", dir.file("out"), "--no-figures", option, value});
  };
  for (const auto& [option, value, range] :
       std::vector<std::tuple<std::string, std::string, std::string>>{{"--every", "0", "[1, 1000]"},
                                                                      {"--beam-dropout", "1", "[0, 1)"},
                                                                      {"--beam-dropout", "-0.1", "[0"},
                                                                      {"--range-max", "0", "(0, 1000]"},
                                                                      {"--odometry-bias", "0.9", "[-0.5"},
                                                                      {"--start-offset", "1,2", "DX,DY,DTHETA_DEG"},
                                                                      {"--start-offset", "1,2,200", "[-180"},
                                                                      {"--fault-seed", "x", "whole number"}}) {
    INFO(option << " " << value);
    const auto [code, err] = replay(option, value);
    CHECK(code == 2);
    CHECK_THAT(err, Catch::Contains("option " + option) && Catch::Contains(range));
  }
  CHECK_FALSE(fs::exists(dir.file("out")));
}
