// A real-log dataset folder (harness/formats/dataset.h): the loader matches relation and keyframe
// stamps to scans within half a unit of their last written digit, reads ACES and Intel with the
// the counts of docs/replay.md, and refuses what is wrong (nan poses, keyframes out of order, a keyframe beyond
// ±10000 m, a log without a return) naming file, line and field.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "carmen_lines.h"
#include "harness/eval/relation_metric.h"
#include "harness/formats/carmen_log.h"
#include "harness/formats/dataset.h"
#include "localizer/pose2.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using hallway::harness::LogError;
using hallway::localizer::Pose2;
using hallway::test::fixed;
using hallway::test::flaser_line;
using hallway::test::join;
using hallway::test::pose_near;
using hallway::test::TempDir;

// The message of the LogError that loading the dataset folder throws, or "no exception".
std::string load_error_of(const std::string& folder) {
  try {
    hallway::harness::load_dataset(folder);
  } catch (const LogError& e) {
    return std::string(e.what());
  }
  return std::string("no exception");
}

// `text` with the first `fields` fields of every data line rewritten with 5 decimals.
std::string rounded_to_5_decimals(const std::string& text, int fields) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') {
      out += line + "\n";
      continue;
    }
    std::istringstream tokens(line);
    std::vector<std::string> t;
    for (std::string s; tokens >> s;) t.push_back(s);
    for (int i = 0; i < fields && i < int(t.size()); ++i) t[i] = fixed(std::stod(t[i]), 5);
    out += join(t) + "\n";
  }
  return out;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("dataset loader matches stamps and reports what is wrong", "[dataset]") {
  TempDir dir("dataset_ok");
  const std::string log = flaser_line(180, {}, {0, 0, 0}, "976052857.337530") + "\n" +
                          "ODOM 0 0 0 0 0 0 976052857.4 bag 0\n" + flaser_line(180, {}, {1, 0, 0}, "976052857.337536") +
                          "\n" + flaser_line(180, {}, {2, 0, 0}, "976052858.000000") + "\n";
  dir.write("toy.clf", log);
  dir.write("toy.relations",
            "976052857.337530 976052857.337536 1.0 0.0 0 0 0 0.1\n"
            "976052858.000000 976052857.3375305 -2.0 0.0 0 0 0 0\n");  // 0.5 µs off: tolerance
  dir.write("toy.keyframes.txt",
            "# header 1\n# header 2\n"
            "976052857.337536 1 5 6 0.5 5 6 0.5\n");
  const auto d = hallway::harness::load_dataset(dir.path().string() + "/");
  CHECK(d.name == dir.path().filename().string());  // the folder's name, the trailing "/" aside
  CHECK(d.name.rfind("hallway_test_dataset_ok_", 0) == 0);
  CHECK(d.log.scans.size() == 3);
  REQUIRE(d.relations.size() == 2);
  CHECK(d.relations[0].from_scan == 0);
  CHECK(d.relations[0].to_scan == 1);
  CHECK_THAT(d.relations[0].T_from_to, pose_near(Pose2{1.0, 0.0, 0.1}, 0.0, 0.0));
  CHECK(d.relations[1].from_scan == 2);
  CHECK(d.relations[1].to_scan == 0);
  REQUIRE(d.keyframes.size() == 1);
  CHECK(d.keyframes[0].scan_index == 1);
  CHECK(d.keyframes[0].line == 3);
  CHECK_THAT(d.keyframes[0].pose, pose_near(Pose2{5, 6, 0.5}, 0.0, 0.0));
  const auto m =
      hallway::harness::relation_metric({d.log.scans[0].odom, d.log.scans[1].odom, d.log.scans[2].odom}, d.relations);
  CHECK(m.translation_errors_m[0] == Approx(0.0).margin(1e-12));
  CHECK(m.rotation_errors_deg[0] == Approx(hallway::localizer::rad_to_deg(0.1)));

  const auto message_of = [&]() { return load_error_of(dir.path().string()); };
  // The close pair (6 µs apart) with a stamp between them: neither within 1 µs -> no match.
  dir.write("toy.relations", "976052857.337530 976052857.337533 1 0 0 0 0 0\n");
  CHECK(message_of() == dir.path().string() +
                            "/toy.relations:1: timestamp2 976052857.337533 matches no "
                            "scan of the log");
  dir.write("toy.relations", "1 2 3\n");
  CHECK(message_of() == dir.path().string() + "/toy.relations:1: expects 8 fields (t1 t2 x y z roll pitch yaw), got 3");
  dir.write("toy.relations", "976052857.337530 976052857.337536 1.0 0.0 0 0 0 0.1\n");
  dir.write("toy.keyframes.txt", "# h\n# h\n976052857.337536 2 5 6 0.5 5 6 0.5\n");
  CHECK(message_of() == dir.path().string() + "/toy.keyframes.txt:3: scan_index 2 but the stamp is that of scan 1");
  dir.write("toy.keyframes.txt", "# h\n# h\n976052857.337536 x 5 6 0.5 5 6 0.5\n");
  CHECK(message_of() == dir.path().string() + "/toy.keyframes.txt:3: field 2 is not a non-negative integer: 'x'");
  dir.write("other.relations", "");
  CHECK(message_of() == dir.path().string() + ": more than one *.relations file: other.relations toy.relations");
  fs::remove(dir.path() / "other.relations");
  fs::remove(dir.path() / "toy.clf");
  CHECK(message_of() == dir.path().string() + ": no *.clf file");
  CHECK_THROWS_WITH(hallway::harness::load_dataset(dir.path().string() + "/nope"),
                    Catch::Contains("nope: no such dataset folder"));
}

TEST_CASE("the ACES dataset loads with the counts of docs/replay.md", "[dataset][real]") {
  const auto d = hallway::harness::load_dataset(hallway::test::dataset_path("aces"));
  CHECK(d.name == "aces");
  CHECK(d.log.scans.size() == 7374);
  CHECK(d.log.odoms.size() == 7375);
  CHECK(d.log.records.size() == 7374 + 7375);
  CHECK(d.log.comment_lines == 2);
  CHECK(d.log.ignored_lines == 0);
  CHECK(d.log.no_return_m == Approx(50.0).margin(1e-5));
  CHECK(d.log.no_return_readings == 11139);
  CHECK(d.relations.size() == 1279);
  REQUIRE(d.keyframes.size() == 440);
  CHECK(d.keyframes.front().scan_index == 136);
  CHECK(d.keyframes.back().scan_index == 7185);
  const auto& first = d.log.scans.front();
  CHECK(std::abs(first.ipc_stamp_s - 70.289900) < 1e-6);
  CHECK(first.scan.ranges_m.size() == 180);
  CHECK(first.scan.ranges_m[0] == Approx(46.56).margin(1e-5));
  CHECK_THAT(first.odom, pose_near(Pose2{-0.000602, 0.012727, -1.570796}, 1e-9, 1e-9));
  CHECK(std::abs(d.log.scans.back().ipc_stamp_s - 1435.809999) < 1e-6);
  // The first keyframe's raw odometry (docs/replay.md: about (-0.14, -0.90, -2.05)).
  CHECK_THAT(d.log.scans[136].odom, pose_near(Pose2{-0.14, -0.90, -2.05}, 0.01, 0.01));
}

TEST_CASE("the Intel dataset loads with the counts of docs/replay.md", "[dataset][real]") {
  const auto d = hallway::harness::load_dataset(hallway::test::dataset_path("intel"));
  CHECK(d.name == "intel");
  CHECK(d.log.scans.size() == 13631);
  CHECK(d.log.odoms.size() == 26915);
  CHECK(d.log.no_return_m == Approx(81.83).margin(1e-5));
  CHECK(d.log.no_return_readings == 68313);
  CHECK(d.relations.size() == 2984);
  REQUIRE(d.keyframes.size() == 910);
  // docs/replay.md: keyframes at scans 169 to 13583, by the file's scan_index column (checked
  // against the stamps by the loader).
  CHECK(d.keyframes.front().scan_index == 169);
  CHECK(d.keyframes.back().scan_index == 13583);
  // docs/replay.md's stamp span is the smallest to the largest stamp; the last line is not the latest.
  double min_stamp = d.log.scans.front().ipc_stamp_s, max_stamp = min_stamp;
  for (const auto& s : d.log.scans) {
    min_stamp = std::min(min_stamp, s.ipc_stamp_s);
    max_stamp = std::max(max_stamp, s.ipc_stamp_s);
  }
  CHECK(std::abs(d.log.scans.front().ipc_stamp_s - 976052857.337530) < 1e-6);
  CHECK(min_stamp == d.log.scans.front().ipc_stamp_s);
  CHECK(std::abs(max_stamp - 976055548.633890) < 1e-6);
  CHECK(std::abs(d.log.scans.back().ipc_stamp_s - 976055548.624744) < 1e-6);
  // docs/replay.md: 631 scans carry a stamp earlier than the scan before them (file order is kept).
  int inversions = 0;
  for (std::size_t i = 1; i < d.log.scans.size(); ++i) {
    inversions += d.log.scans[i].ipc_stamp_s < d.log.scans[i - 1].ipc_stamp_s;
  }
  CHECK(inversions == 631);
  CHECK(d.log.backward_stamps == 631);  // the reader's own count, reported by the replay
  CHECK(d.log.repeated_stamps == 0);
  int backwards = 0;
  for (const auto& r : d.relations) backwards += r.from_stamp_s > r.to_stamp_s;
  CHECK(backwards == 6);
}

TEST_CASE("a stamp matches the only scan within half a unit of its last written digit", "[dataset]") {
  TempDir dir("dataset_decimals");
  dir.write("toy.clf", flaser_line(180, {}, {0, 0, 0}, "976052857.337530") + "\n" +
                           flaser_line(180, {}, {1, 0, 0}, "976052857.337536") + "\n" +
                           flaser_line(180, {}, {2, 0, 0}, "976052858.000000") + "\n");
  dir.write("toy.keyframes.txt", "# h\n# h\n976052858.0 2 5 6 0.5 5 6 0.5\n");  // 1 decimal, exact
  const auto message_of = [&]() { return load_error_of(dir.path().string()); };
  // 5 decimals: ±5 µs; .337536 is 4 µs away, .337530 10 µs.
  dir.write("toy.relations", "976052857.33754 976052858.00000 1 0 0 0 0 0\n");
  const auto d = hallway::harness::load_dataset(dir.path().string());
  REQUIRE(d.relations.size() == 1);
  CHECK(d.relations[0].from_scan == 1);
  CHECK(d.relations[0].to_scan == 2);
  // 4 decimals: ±50 µs holds both scans of the close pair: two matches, exit 2 naming the line.
  dir.write("toy.relations", "976052857.3375 976052858.00000 1 0 0 0 0 0\n");
  CHECK(message_of() == dir.path().string() +
                            "/toy.relations:1: timestamp1 976052857.3375 matches 2 scans of the log within "
                            "5e-05 s; write more decimals");
  // 6 decimals: the stated 1 µs tolerance; 3 µs from either scan is none.
  dir.write("toy.relations", "976052857.337533 976052858.00000 1 0 0 0 0 0\n");
  CHECK_THAT(message_of(), Catch::Contains("timestamp1 976052857.337533 matches no scan of the log"));
}

TEST_CASE("ACES relations and keyframes rounded to 5 decimals resolve to the same scans", "[dataset][real]") {
  const std::string aces = hallway::test::dataset_path("aces");
  TempDir dir("dataset_aces_5_decimals");
  fs::create_symlink(fs::absolute(aces + "/aces.clf"), dir.path() / "aces.clf");
  const std::string relations = read_text(aces + "/aces.relations");
  const std::string keyframes = read_text(aces + "/aces.keyframes.txt");
  dir.write("aces.relations", rounded_to_5_decimals(relations, 2));
  dir.write("aces.keyframes.txt", rounded_to_5_decimals(keyframes, 1));
  REQUIRE(read_text(dir.path().string() + "/aces.relations") != relations);  // the copy did lose digits

  const auto original = hallway::harness::load_dataset(aces);
  const auto rounded = hallway::harness::load_dataset(dir.path().string());
  REQUIRE(rounded.relations.size() == original.relations.size());
  for (std::size_t i = 0; i < original.relations.size(); ++i) {
    INFO("relation " << i);
    CHECK(rounded.relations[i].from_scan == original.relations[i].from_scan);
    CHECK(rounded.relations[i].to_scan == original.relations[i].to_scan);
  }
  REQUIRE(rounded.keyframes.size() == original.keyframes.size());
  for (std::size_t i = 0; i < original.keyframes.size(); ++i)
    CHECK(rounded.keyframes[i].scan_index == original.keyframes[i].scan_index);
}

TEST_CASE("a nan or inf pose in a keyframes file is exit 2 naming file, line and field", "[dataset]") {
  TempDir dir("nonfinite_keyframes");
  dir.write("toy.clf", flaser_line(180, {}, {0, 0, 0}, "976052857.337530") + "\n" +
                           flaser_line(180, {}, {1, 0, 0}, "976052858.000000") + "\n");
  dir.write("toy.relations", "976052857.337530 976052858.000000 1 0 0 0 0 0\n");
  for (const char* bad : {"nan", "inf"}) {
    dir.write("toy.keyframes.txt", std::string("# h\n# h\n976052858.0 1 ") + bad + " 6 0.5 5 6 0.5\n");
    const std::string message = load_error_of(dir.path().string());
    INFO(message);
    CHECK(message.find("toy.keyframes.txt:3") != std::string::npos);
    CHECK(message.find("not finite") != std::string::npos);
  }
}

TEST_CASE("keyframes out of log order are refused naming the line, a log with no scan is named itself", "[dataset]") {
  TempDir dir("keyframe_order");
  dir.write("toy.clf", flaser_line(180, {}, {0, 0, 0}, "976052857.000000") + "\n" +
                           flaser_line(180, {}, {1, 0, 0}, "976052858.000000") + "\n" +
                           flaser_line(180, {}, {2, 0, 0}, "976052859.000000") + "\n");
  dir.write("toy.relations", "976052857.000000 976052858.000000 1 0 0 0 0 0\n");
  dir.write("toy.keyframes.txt", "976052857.0 0 0 0 0 0 0 0\n976052859.0 2 2 0 0 2 0 0\n976052858.0 1 1 0 0 1 0 0\n");
  std::string message = load_error_of(dir.path().string());
  INFO(message);
  CHECK(message.find("toy.keyframes.txt:3") != std::string::npos);
  CHECK(message.find("does not increase") != std::string::npos);
  // The same keyframe twice is refused the same way.
  dir.write("toy.keyframes.txt", "976052857.0 0 0 0 0 0 0 0\n976052857.0 0 0 0 0 0 0 0\n");
  CHECK(load_error_of(dir.path().string()).find("toy.keyframes.txt:2") != std::string::npos);
  // A .clf of binary garbage is reported against the log, not against the relations.
  dir.write("toy.clf", std::string("\x01\x02\xff\xfe garbage \x7f\n", 15));
  message = load_error_of(dir.path().string());
  CHECK(message.find("toy.clf") != std::string::npos);
  CHECK(message.find("toy.relations") == std::string::npos);
}

TEST_CASE("a keyframe beyond ±10000 m and a log without a single return are refused by name", "[dataset]") {
  TempDir dir("far_keyframe");
  dir.write("toy.clf", flaser_line(180, {}, {0, 0, 0}, "976052857.000000") + "\n" +
                           flaser_line(180, {}, {1, 0, 0}, "976052858.000000") + "\n");
  dir.write("toy.relations", "976052857.000000 976052858.000000 1 0 0 0 0 0\n");
  dir.write("toy.keyframes.txt", "976052857.0 0 0 0 0 0 0 0\n976052858.0 1 1000000 0 0 1 0 0\n");
  std::string message = load_error_of(dir.path().string());
  INFO(message);
  CHECK(message.find("toy.keyframes.txt:2") != std::string::npos);
  CHECK(message.find("10000 m") != std::string::npos);
  // Every reading 0: nothing to match.
  auto zeros = [](const std::string& odom_x, const std::string& stamp) {
    std::string line = "FLASER 180";
    for (int i = 0; i < 180; ++i) line += " 0.00";
    return line + " 0 0 0 " + odom_x + " 0 0 " + stamp + " bag 0";
  };
  const std::string zeros1 = zeros("0", "976052857.000000"), zeros2 = zeros("1", "976052858.000000");
  dir.write("toy.clf", zeros1 + "\n" + zeros2 + "\n");
  dir.write("toy.keyframes.txt", "976052857.0 0 0 0 0 0 0 0\n976052858.0 1 1 0 0 1 0 0\n");
  message = load_error_of(dir.path().string());
  CHECK(message.find("toy.clf") != std::string::npos);
  CHECK(message.find("no reading in the file is a return") != std::string::npos);
}
