// --per-query of bench keyframes and bench relocalize (harness/bench/per_query.h): one row per
// query and run, whose outcomes add up to the bench's own rates.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "harness/bench/keyframe_bench.h"
#include "harness/bench/per_query.h"
#include "harness/bench/relocalize_bench.h"
#include "harness/formats/dataset.h"
#include "room_log.h"
#include "test_support.h"

namespace {

// The CSV's rows (header first), each split at commas.
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

std::size_t count_rows(const std::vector<hallway::harness::QueryRecord>& records, const std::string& run,
                       const std::string& outcome) {
  std::size_t n = 0;
  for (const auto& r : records) n += r.run == run && r.outcome == outcome;
  return n;
}

}  // namespace

TEST_CASE("bench keyframes --per-query: a row per matcher and query, adding up to the success rate", "[bench]") {
  hallway::test::TempDir dir("per_query_kf");
  const hallway::test::RoomLog room = hallway::test::write_room_dataset(dir);
  const hallway::harness::Dataset d = hallway::harness::load_dataset(room.folder);
  hallway::harness::KeyframeBenchConfig config;
  config.repeat = 1;
  config.oracle_queries = 0;
  const hallway::harness::KeyframeBenchResult r = hallway::harness::run_keyframe_bench(d, config);
  REQUIRE(r.per_query.size() == 2 * r.queries);
  for (const auto& row : r.rows) {
    if (row.name == "prediction") continue;
    INFO(row.name);
    CHECK(double(count_rows(r.per_query, row.name, "success")) / double(r.queries) == Approx(row.score.success_rate));
    CHECK(count_rows(r.per_query, row.name, "success") + count_rows(r.per_query, row.name, "miss") == r.queries);
  }
  const hallway::harness::QueryRecord& first = r.per_query.front();
  CHECK(first.run == "csm");
  CHECK(first.keyframe == 1);
  CHECK(first.scan_index == d.keyframes[1].scan_index);
  CHECK(first.stamp_s == d.keyframes[1].stamp_s);
  CHECK(first.verdict == "ok");
  CHECK(first.farthest_range_m > 1.0);
  CHECK(first.farthest_range_m == hallway::harness::farthest_range_m(d.log.scans[first.scan_index].scan));

  const std::vector<std::vector<std::string>> rows = csv_rows(hallway::harness::per_query_csv(r.per_query));
  REQUIRE(rows.size() == r.per_query.size() + 1);
  CHECK(rows[0].front() == "run");
  for (const auto& row : rows) CHECK(row.size() == 16);
  CHECK(rows[1][0] == "csm");
  CHECK(rows[1][4] != "");  // the start offset of a prediction

  // On the command line; and an output that is the dataset's own file is refused.
  const std::string csv = dir.file("kf.csv");
  CHECK(hallway::test::cli({"bench", "keyframes", room.folder, "--repeat", "1", "--per-query", csv}).first == 0);
  CHECK(csv_rows(hallway::test::read_file(csv)).size() == r.per_query.size() + 1);
  const auto [code, err] =
      hallway::test::cli({"bench", "keyframes", room.folder, "--per-query", room.folder + "/room.clf"});
  CHECK(code == 2);
  CHECK(err.find("--per-query") != std::string::npos);
  // Two outputs on one path would keep only the one written last.
  const auto [same, same_err] =
      hallway::test::cli({"bench", "keyframes", room.folder, "--out", csv, "--per-query", csv});
  CHECK(same == 2);
  CHECK(same_err.find("are both") != std::string::npos);
}

TEST_CASE("bench relocalize --per-query: a row per history and query, verdicts as the rates count them", "[bench]") {
  hallway::test::TempDir dir("per_query_rl");
  const hallway::test::RoomLog room = hallway::test::write_room_dataset(dir);
  const hallway::harness::Dataset d = hallway::harness::load_dataset(room.folder);
  hallway::harness::RelocalizeBenchConfig config;
  config.histories = {0, 3};
  const hallway::harness::RelocalizeBenchResult r = hallway::harness::run_relocalize_bench(d, config);
  REQUIRE(r.per_query.size() == 2 * r.queries);
  for (const auto& run : r.runs) {
    const std::string name = "history " + std::to_string(run.history);
    INFO(name);
    std::size_t found = 0;
    for (const auto& q : r.per_query) found += q.run == name && q.verdict == "found";
    CHECK(double(found) / double(r.queries) == Approx(run.found_rate));
    CHECK(double(count_rows(r.per_query, name, "success")) / double(r.queries) == Approx(run.success_rate));
    CHECK(double(count_rows(r.per_query, name, "wrong")) / double(r.queries) == Approx(run.wrong_rate));
  }
  // Each row's outcome from its own errors, by the bench's limits (the rates above are sums of these).
  for (const auto& q : r.per_query) {
    const double dt = std::hypot(q.result.x - q.reference.x, q.result.y - q.reference.y);
    const double dr = std::abs(std::remainder(q.result.theta - q.reference.theta, 2.0 * M_PI));
    const std::string expected = q.verdict != "found"                                                    ? "not_found"
                                 : dt < config.success_translation_m && dr < config.success_rotation_rad ? "success"
                                 : dt > config.wrong_translation_m || dr > config.wrong_rotation_rad     ? "wrong"
                                                                                                         : "off";
    CHECK(q.outcome == expected);
  }
  const std::vector<std::vector<std::string>> rows = csv_rows(hallway::harness::per_query_csv(r.per_query));
  CHECK(rows[1][0] == "history 0");
  CHECK(rows[1][4] == "");  // no start: a whole-map search
}
