// ROS 1 bags out (harness/formats/ros_bag_writer.h, harness/run/run_bag.h) and a bag's replay
// without a reference (replay --bag --map): a run's run.bag read back with rosbag's own reader
// against the run's TUM and CARMEN files, then replayed against the run's map.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.h"
#include "harness/eval/agreement.h"
#include "harness/figures/figures.h"
#include "harness/formats/dataset.h"
#include "harness/formats/ros_bag.h"
#include "harness/formats/ros_bag_writer.h"
#include "harness/formats/trajectory_io.h"
#include "short_scenario.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using hallway::localizer::Pose2;
using hallway::test::cli;
using hallway::test::TempDir;

double yaw_of(const geometry_msgs::Quaternion& q) { return 2.0 * std::atan2(q.z, q.w); }

// Every message of one topic, in the bag's time order.
template <typename T>
std::vector<boost::shared_ptr<T>> bag_messages(const std::string& bag_path, const std::string& topic) {
  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  std::vector<boost::shared_ptr<T>> out;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topic)))
    out.push_back(m.instantiate<T>());
  return out;
}

std::size_t lines_starting(const std::string& path, const std::string& word) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(word + " ", 0) == 0;
  return n;
}

// The topic's PoseStamped messages equal the TUM file's poses (which have 6 and 9 decimals).
void check_poses_equal_tum(const std::string& bag_path, const std::string& topic, const fs::path& tum) {
  std::vector<double> stamps;
  std::vector<Pose2> poses;
  hallway::harness::read_tum(tum, stamps, poses);
  const auto msgs = bag_messages<geometry_msgs::PoseStamped>(bag_path, topic);
  REQUIRE(msgs.size() == poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    INFO(topic << " message " << i);
    CHECK(msgs[i]->header.frame_id == "map");
    CHECK(msgs[i]->header.stamp.toSec() == Approx(stamps[i]).margin(1e-6));
    CHECK(msgs[i]->pose.position.x == Approx(poses[i].x).margin(2e-6));
    CHECK(msgs[i]->pose.position.y == Approx(poses[i].y).margin(2e-6));
    CHECK(std::remainder(yaw_of(msgs[i]->pose.orientation) - poses[i].theta, 2 * M_PI) == Approx(0.0).margin(2e-6));
  }
}

nlohmann::json json_file(const fs::path& path) {
  return nlohmann::json::parse(hallway::test::read_file(path.string()));
}

}  // namespace

TEST_CASE("run --write-bag: run.bag holds the readings and tracks of the run's files", "[bag][bag_out]") {
  TempDir dir("bag_out_run");
  const std::string scenario = hallway::test::short_scenario(dir, "short");
  const auto [code, err] = cli({"run", scenario, "--out", dir.file("out"), "--no-figures", "--write-bag"});
  REQUIRE(code == 0);
  const fs::path run = dir.file("out/short");
  const std::string bag_path = (run / "run.bag").string();

  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  std::map<std::string, std::string> types;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) types[c->topic] = c->datatype;
  CHECK(types == std::map<std::string, std::string>{{"/estimate/csm", "geometry_msgs/PoseStamped"},
                                                    {"/estimate/odometry", "geometry_msgs/PoseStamped"},
                                                    {"/ground_truth", "geometry_msgs/PoseStamped"},
                                                    {"/odom", "nav_msgs/Odometry"},
                                                    {"/scan", "sensor_msgs/LaserScan"},
                                                    {"/tf_static", "tf2_msgs/TFMessage"}});

  // The readings: one /scan per ROBOTLASER1 line and one /odom per ODOM line of sensors.clf.
  const auto scans = bag_messages<sensor_msgs::LaserScan>(bag_path, "/scan");
  const auto odom = bag_messages<nav_msgs::Odometry>(bag_path, "/odom");
  CHECK(scans.size() == lines_starting((run / "sensors.clf").string(), "ROBOTLASER1"));
  CHECK(odom.size() == lines_starting((run / "sensors.clf").string(), "ODOM"));
  REQUIRE_FALSE(scans.empty());
  CHECK(scans[0]->header.frame_id == "laser");
  CHECK(scans[0]->ranges.size() == 541);  // the LMS111 at 0.5 deg over 270 deg
  CHECK(scans[0]->angle_max == Approx(-scans[0]->angle_min));
  std::size_t outside = 0, no_returns = 0;  // REP 117: a no-return is +Inf, the rest within the limits
  for (const auto& s : scans)
    for (const float r : s->ranges) {
      no_returns += std::isinf(r);
      outside += !std::isinf(r) && !(r >= s->range_min && r < s->range_max);
    }
  CHECK(outside == 0);
  CHECK(no_returns > 0);  // the office loop has openings beyond 20 m
  CHECK(odom[0]->header.frame_id == "odom");
  CHECK(odom[0]->child_frame_id == "base_link");

  // The mount, latched on /tf_static, as tf2's static broadcaster does.
  const auto statics = bag_messages<tf2_msgs::TFMessage>(bag_path, "/tf_static");
  REQUIRE(statics.size() == 1);
  REQUIRE(statics[0]->transforms.size() == 1);
  CHECK(statics[0]->transforms[0].header.frame_id == "base_link");
  CHECK(statics[0]->transforms[0].child_frame_id == "laser");
  CHECK(statics[0]->transforms[0].transform.translation.x == Approx(0.1));  // the TurtleBot2's mount
  for (const rosbag::ConnectionInfo* c : rosbag::View(bag, rosbag::TopicQuery("/tf_static")).getConnections())
    CHECK(c->header->at("latching") == "1");

  // The tracks: the TUM files' poses at the same stamps.
  check_poses_equal_tum(bag_path, "/ground_truth", run / "ground_truth.tum");
  check_poses_equal_tum(bag_path, "/estimate/csm", run / "csm.tum");
  check_poses_equal_tum(bag_path, "/estimate/odometry", run / "odometry.tum");

  // hallway's own reader takes it as a recording: the scans of sensors.clf, the mount from /tf_static.
  const hallway::harness::CarmenLog log = hallway::harness::read_ros_bag(bag_path);
  REQUIRE(log.scans.size() == scans.size());
  CHECK(log.scans[0].scan.T_base_laser.x == Approx(0.1));
  CHECK(log.scans[0].has_odom);
}

TEST_CASE("a run's bag and a replay's bag are the same bytes whatever --jobs", "[bag][bag_out]") {
  TempDir dir("bag_out_jobs");
  const std::string scenario = hallway::test::short_scenario(dir, "short");
  REQUIRE(cli({"run", scenario, "--out", dir.file("a"), "--no-figures", "--write-bag", "--jobs", "1"}).first == 0);
  REQUIRE(cli({"run", scenario, "--out", dir.file("b"), "--no-figures", "--write-bag", "--jobs", "2"}).first == 0);
  CHECK(hallway::test::read_file(dir.file("a/short/run.bag")) == hallway::test::read_file(dir.file("b/short/run.bag")));
  const std::vector<std::string> replay{"replay",
                                        "--bag",
                                        dir.file("a/short/run.bag"),
                                        "--map",
                                        dir.file("a/short/map.yaml"),
                                        "--start",
                                        "2,2,0",
                                        "--variants",
                                        "csm,csm_linefit",
                                        "--no-figures",
                                        "--write-bag"};
  auto one = replay, two = replay;
  one.insert(one.end(), {"--out", dir.file("r1"), "--jobs", "1"});
  two.insert(two.end(), {"--out", dir.file("r2"), "--jobs", "2"});
  REQUIRE(cli(one).first == 0);
  REQUIRE(cli(two).first == 0);
  CHECK(hallway::test::read_file(dir.file("r1/run/replay.bag")) ==
        hallway::test::read_file(dir.file("r2/run/replay.bag")));
  CHECK(hallway::test::read_file(dir.file("r1/run/per_scan.csv")) ==
        hallway::test::read_file(dir.file("r2/run/per_scan.csv")));
}

TEST_CASE("replay --bag --map: no reference, the figures that need none, tracks as the run's", "[bag][bag_out]") {
  TempDir dir("bag_out_replay");
  const std::string scenario = hallway::test::short_scenario(dir, "short");
  REQUIRE(cli({"run", scenario, "--out", dir.file("out"), "--no-figures", "--write-bag", "--variants",
               "odometry,csm,csm_linefit"})
              .first == 0);
  const fs::path run = dir.file("out/short");
  // The bag's first scan is 0.04 s in, where the robot is still at the start within a millimetre.
  const auto [code, err] =
      cli({"replay", "--bag", (run / "run.bag").string(), "--map", (run / "map.yaml").string(), "--start", "2,2,0",
           "--variants", "csm,csm_linefit", "--out", dir.file("rep"), "--no-figures", "--write-bag"});
  INFO(err);
  REQUIRE(code == 0);
  const fs::path rep = dir.file("rep/run");
  const nlohmann::json m = json_file(rep / "metrics.json");
  CHECK(m["source"] == "ros_bag");
  CHECK(m["reference"]["source"] == "none");
  CHECK(m["reference"]["map_path"] == (run / "map.yaml").string());
  CHECK(m["localizer_start"] == "known");
  for (const std::string v : {"csm", "csm_linefit"}) {
    INFO(v);
    const nlohmann::json& j = m["variants"][v];
    CHECK_FALSE(j.contains("ape_rmse_translation_m"));  // left out, not written as 0
    CHECK_FALSE(j.contains("relations"));
    CHECK(j["matching_rate"].get<double>() > 0.95);
    CHECK(j["tracking"]["lost_scans"] == 0);
  }
  const nlohmann::json& g = m["variants"]["csm"]["agreement"]["csm_linefit"];
  CHECK(g["scans"] == m["scans"]);
  CHECK(g["rms_translation_m"].get<double>() < 0.01);
  CHECK(g == m["variants"]["csm_linefit"]["agreement"]["csm"]);
  CHECK_FALSE(fs::exists(rep / "reference.tum"));
  const std::string report = hallway::test::read_file((rep / "report.md").string());
  CHECK(report.find("**No reference**") != std::string::npos);
  CHECK(report.find("## Agreement between variants") != std::string::npos);
  CHECK(report.find("APE translation RMSE") == std::string::npos);

  // The same scans and odometry as the run: csm's track is the run's within 5 mm.
  std::vector<double> t_run, t_rep;
  std::vector<Pose2> p_run, p_rep;
  hallway::harness::read_tum(run / "csm.tum", t_run, p_run);
  hallway::harness::read_tum(rep / "csm.tum", t_rep, p_rep);
  REQUIRE(p_rep.size() == p_run.size());
  for (std::size_t i = 0; i < p_run.size(); ++i)
    CHECK(std::hypot(p_run[i].x - p_rep[i].x, p_run[i].y - p_rep[i].y) < 0.005);
  // Figures without a reference: no error figures, agreement.png instead (they threw before).
  if (hallway::harness::figures_built()) {
    const auto drawn = hallway::harness::draw_results_figures(rep, 400);
    CHECK(std::find(drawn.begin(), drawn.end(), "agreement.png") != drawn.end());
    CHECK(std::find(drawn.begin(), drawn.end(), "translation_error.png") == drawn.end());
    CHECK(fs::exists(rep / "agreement.png"));
  }
  // replay.bag: the replayed readings and tracks, no /reference without one.
  CHECK(bag_messages<geometry_msgs::PoseStamped>((rep / "replay.bag").string(), "/estimate/csm").size() ==
        p_rep.size());
  CHECK(bag_messages<geometry_msgs::PoseStamped>((rep / "replay.bag").string(), "/reference").empty());
  CHECK(bag_messages<sensor_msgs::LaserScan>((rep / "replay.bag").string(), "/scan").size() == p_rep.size());
}

TEST_CASE("replay --bag --map: a bound that needs a reference is not measured, one that needs none is",
          "[bag][bag_out]") {
  TempDir dir("bag_out_expect");
  const std::string scenario = hallway::test::short_scenario(dir, "short");
  REQUIRE(cli({"run", scenario, "--out", dir.file("out"), "--no-figures", "--write-bag"}).first == 0);
  const auto replay = [&](const std::string& bounds) {
    hallway::test::write_file(dir.file("expect.yaml"), bounds);
    return cli({"replay", "--bag", dir.file("out/short/run.bag"), "--map", dir.file("out/short/map.yaml"), "--start",
                "2,2,0", "--variants", "csm", "--out", dir.file("rep"), "--no-figures", "--expect",
                dir.file("expect.yaml")})
        .first;
  };
  CHECK(replay("csm:\n  min_matching_rate: 0.9\n  max_tracking_lost_scans: 0\n") == 0);
  CHECK(replay("csm:\n  min_matching_rate: 0.999999\n") == 0);      // the simulated map matches every beam
  CHECK(replay("csm:\n  max_ape_rmse_translation_m: 1.0\n") == 1);  // no reference: not measured, failed
  const nlohmann::json m = json_file(dir.file("rep/run/metrics.json"));
  REQUIRE(m["expect"]["checks"].size() == 1);
  CHECK(m["expect"]["checks"][0]["measured"] == false);
  CHECK(m["expect"]["checks"][0]["passed"] == false);
  // The bounds' `dataset:` names the bag (its file name without .bag), as it names a folder.
  CHECK(replay("dataset: run\ncsm:\n  min_matching_rate: 0.9\n") == 0);
  CHECK(replay("dataset: aces\ncsm:\n  min_matching_rate: 0.9\n") == 2);
}

TEST_CASE("replay --map: its options go with --bag, no DATASET_DIR, and one start", "[bag][bag_out]") {
  TempDir dir("bag_out_options");
  const auto refused = [&](std::vector<std::string> args, const std::string& says) {
    args.insert(args.begin(), "replay");
    args.insert(args.end(), {"--out", dir.file("out")});
    const auto [code, err] = cli(args);
    INFO(err);
    CHECK(code == 2);
    CHECK(err.find(says) != std::string::npos);
    CHECK_FALSE(fs::exists(dir.file("out")));
  };
  const std::string bag = hallway::test::dataset_path("bags/aces.orig.bag");
  refused({"--map", "m.yaml", "--start", "0,0,0"}, "--map: give --bag FILE.bag too");
  refused({"--bag", bag, "--map", "m.yaml"}, "give --start X,Y,THETA_DEG");
  refused({"--bag", bag, "--map", "m.yaml", "--start", "0,0,0", "--unknown-start"}, "one of them");
  refused({"--bag", bag, "--map", "m.yaml", "--start", "0,0"}, "option --start: expected X,Y,THETA_DEG");
  refused({"--bag", bag, "--map", "m.yaml", "--start", "0,0,0", "--resolution", "0.1"}, "--map has its own");
  refused({"--bag", bag, "--map", "m.yaml", "--start", "0,0,0", "--set", "localizer.map_resolution_m=0.1"},
          "--map has its own");
  refused({"ds", "--bag", bag, "--map", "m.yaml", "--start", "0,0,0"}, "not both (got 'ds')");
  refused({"ds", "--start", "0,0,0"}, "--start goes with --map");
  refused({"--bag", bag, "--map", dir.file("none.yaml"), "--start", "0,0,0"}, "none.yaml");

  // A bag and map inside the results folder the replay would replace (the bag's stem names it).
  const std::string scenario = hallway::test::short_scenario(dir, "run");
  REQUIRE(cli({"run", scenario, "--out", dir.file("res"), "--no-figures", "--write-bag"}).first == 0);
  const auto [code, err] = cli({"replay", "--bag", dir.file("res/run/run.bag"), "--map", dir.file("res/run/map.yaml"),
                                "--start", "2,2,0", "--out", dir.file("res")});
  CHECK(code == 2);
  CHECK(err.find("lies inside the results folder of") != std::string::npos);
  CHECK(fs::exists(dir.file("res/run/run.bag")));  // untouched
}

TEST_CASE("agreement: distances at the scans where both variants hold a pose", "[bag_out]") {
  hallway::harness::RunRecord run;
  run.stamps_s = {0.0, 1.0, 2.0, 3.0};
  const auto track = [](const std::string& name, double dy) {
    hallway::harness::VariantTrack t;
    t.name = name;
    for (int i = 0; i < 4; ++i) {
      hallway::harness::ScanRecord s;
      s.estimate.pose = {double(i), dy * i, 0.01 * dy};
      t.scans.push_back(s);
    }
    return t;
  };
  run.variants = {track("odometry", 5.0), track("a", 0.0), track("b", 0.1), track("c", 0.0)};
  run.variants[2].scans[3].estimate.state = hallway::localizer::TrackState::kLost;  // b is lost at scan 3
  const auto g = hallway::harness::track_agreement(run);
  CHECK(g.count("odometry") == 0);  // dead reckoning's drift is the APE's business
  const hallway::harness::TrackAgreement& ab = g.at("a").at("b");
  CHECK(ab.scans == 3);  // scan 3 left out
  CHECK(ab.rms_translation_m == Approx(std::sqrt((0.0 + 0.01 + 0.04) / 3.0)));
  CHECK(ab.max_translation_m == Approx(0.2));
  CHECK(g.at("b").at("a").rms_translation_m == ab.rms_translation_m);
  CHECK(g.at("a").at("c").scans == 4);
  CHECK(g.at("a").at("c").rms_translation_m == 0.0);
}

TEST_CASE("a dataset folder whose log is a bag replays as with --bag, and one with two logs is refused",
          "[real][bag]") {
  TempDir dir("bag_folder");
  const fs::path folder = dir.file("aces");
  fs::create_directories(folder);
  fs::create_symlink(hallway::test::dataset_path("bags/aces.orig.bag"), folder / "aces.orig.bag");
  fs::create_symlink(hallway::test::dataset_path("aces/aces.relations"), folder / "aces.relations");
  fs::create_symlink(hallway::test::dataset_path("aces/aces.keyframes.txt"), folder / "aces.keyframes.txt");
  const hallway::harness::Dataset d = hallway::harness::load_dataset(folder.string());
  CHECK(d.name == "aces");
  CHECK(d.log_path == (folder / "aces.orig.bag").string());
  CHECK(d.log.scans.size() == 7374);
  CHECK(d.keyframes.size() ==
        hallway::harness::read_keyframes(hallway::test::dataset_path("aces/aces.keyframes.txt")).size());
  const auto [code, err] =
      cli({"replay", folder.string(), "--variants", "csm", "--every", "20", "--no-figures", "--out", dir.file("out")});
  INFO(err);
  REQUIRE(code == 0);
  CHECK(json_file(dir.file("out/aces/metrics.json"))["source"] == "ros_bag");

  fs::create_symlink(hallway::test::dataset_path("aces/aces.clf"), folder / "aces.clf");
  CHECK_THROWS_WITH(hallway::harness::load_dataset(folder.string()),
                    Catch::Contains("holds a *.clf and a *.bag; a dataset folder holds one log"));
}

TEST_CASE("a scan without a stated no-return value is written with a finite range_max and reads back", "[bag_out]") {
  const TempDir dir("bag_range_max");
  const std::string path = dir.file("no_max.bag");
  hallway::localizer::LaserScan scan;
  scan.stamp_s = 1.5;
  scan.angle_min_rad = -0.5;
  scan.angle_increment_rad = 0.25;
  scan.range_min_m = 0.1;
  scan.range_max_m = std::numeric_limits<double>::infinity();  // a FLASER log without a no-return value
  const float inf = std::numeric_limits<float>::infinity();
  scan.ranges_m = {1.0f, 52.5f, -inf, inf, 3.0f};
  {
    hallway::harness::BagWriter bag(path);
    bag.static_transform(0.0, "base_link", "laser", Pose2{0.1, 0.0, 0.0});
    bag.odometry("/odom", 1.0, Pose2{0.0, 0.0, 0.0}, "odom", "base_link", 0.0, 0.0);
    bag.scan("/scan", scan, "laser");
    bag.odometry("/odom", 2.0, Pose2{0.1, 0.0, 0.0}, "odom", "base_link", 0.1, 0.0);
    bag.close();
  }
  const auto msgs = bag_messages<sensor_msgs::LaserScan>(path, "/scan");
  REQUIRE(msgs.size() == 1);
  CHECK(std::isfinite(msgs[0]->range_max));
  CHECK(msgs[0]->range_max > 52.5f);
  CHECK(msgs[0]->ranges[1] == 52.5f);  // the farthest reading stays a return
  CHECK(msgs[0]->ranges[2] == -inf);   // REP 117's "too close" is kept
  CHECK(msgs[0]->ranges[3] == inf);
  const hallway::harness::CarmenLog log = hallway::harness::read_ros_bag(path);  // hallway's reader takes it
  REQUIRE(log.scans.size() == 1);
  CHECK(log.scans[0].scan.ranges_m[1] == 52.5f);
  CHECK(log.scans[0].scan.range_max_m > 52.5);
}
