// Tests of the real-log replay: the map from keyframes, the replay loop and its scores, the
// output folder and its errors, the --expect bounds, and the keyframe-match protocol, on the
// synthetic room log of room_log.h. Its options (--set, faults) are test_replay_options.cpp.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.h"
#include "harness/app/cli.h"
#include "harness/bench/keyframe_bench.h"
#include "harness/eval/replay_expect.h"
#include "harness/eval/replay_metrics.h"
#include "harness/formats/dataset.h"
#include "harness/formats/trajectory_io.h"
#include "harness/replay/keyframe_map.h"
#include "harness/replay/replay.h"
#include "localizer/likelihood_field.h"
#include "room_log.h"
#include "test_support.h"

using namespace hallway;
namespace fs = std::filesystem;
using localizer::Pose2;
using test::kRoomX;
using test::kRoomY;
using test::RoomLog;
using test::write_room_dataset;

namespace {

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
  const localizer::OccupancyGrid grid = harness::keyframe_map(d.log, split.map, {}, d.keyframes_path);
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
  const localizer::OccupancyGrid grid = harness::keyframe_map(d.log, split.map, {}, d.keyframes_path);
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
        "\"skipped_lines\": 0", "\"passed\": true", "\"localizer_start\": \"known\""}) {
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

TEST_CASE("a replay with an unknown start says so in metrics.json and report.md", "[replay][cli]") {
  test::TempDir dir("replay_unknown");
  const RoomLog room = write_room_dataset(dir, 60);
  const fs::path out = dir.path() / "out";
  const auto [code, err] =
      cli({"replay", room.folder, "--out", out.string(), "--variants", "csm", "--no-figures", "--unknown-start"});
  INFO(err);
  REQUIRE(code == 0);
  CHECK_THAT(test::read_file((out / "room/metrics.json").string()),
             Catch::Contains("\"localizer_start\": \"unknown\""));
  const std::string report = test::read_file((out / "room/report.md").string());
  CHECK_THAT(report, Catch::Contains("started without a pose") && !Catch::Contains("at its corrected pose)"));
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
