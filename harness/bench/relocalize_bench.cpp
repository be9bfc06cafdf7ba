#include "harness/bench/relocalize_bench.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "harness/eval/metrics.h"
#include "harness/replay/keyframe_map.h"
#include "harness/run/stopwatch.h"

namespace hallway::harness {

namespace {

// Keyframe k's scan and the `history` scans before it, located over the whole map, scored.
QueryRecord locate_query(const Dataset& d, std::size_t k, int history, const localizer::GlobalLocalizer& global,
                         const RelocalizeBenchConfig& config) {
  const Keyframe& kf = d.keyframes[k];
  std::vector<const localizer::LaserScan*> scans;
  std::vector<localizer::Pose2> odom;
  const std::size_t first = kf.scan_index >= std::size_t(history) ? kf.scan_index - std::size_t(history) : 0;
  for (std::size_t s = first; s <= kf.scan_index; ++s) {
    scans.push_back(&d.log.scans[s].scan);
    odom.push_back(d.log.scans[s].odom);
  }
  const auto q0 = Clock::now();
  const localizer::GlobalResult g = global.locate(localizer::query_cloud(scans, odom, scans.size() - 1), scans.back());
  QueryRecord rec;
  rec.ms = ms_since(q0);
  rec.run = "history " + std::to_string(history);
  rec.keyframe = k;
  rec.scan_index = kf.scan_index;
  rec.stamp_s = kf.stamp_s;
  rec.reference = kf.pose;
  rec.result = g.pose;
  rec.score = g.refined_score;
  rec.verdict = localizer::global_verdict_name(g.verdict);
  rec.farthest_range_m = farthest_range_m(*scans.back());
  rec.outcome = "not_found";
  if (g.verdict == localizer::GlobalVerdict::kFound) {
    const double dt = std::hypot(g.pose.x - kf.pose.x, g.pose.y - kf.pose.y);
    const double dr = std::abs(localizer::wrap_angle(g.pose.theta - kf.pose.theta));
    const bool success = dt < config.success_translation_m && dr < config.success_rotation_rad;
    const bool wrong = dt > config.wrong_translation_m || dr > config.wrong_rotation_rad;
    rec.outcome = success ? "success" : wrong ? "wrong" : "off";
  }
  return rec;
}

}  // namespace

RelocalizeBenchResult run_relocalize_bench(const Dataset& d, const RelocalizeBenchConfig& config) {
  RelocalizeBenchResult r;
  r.dataset = d.name;
  const auto t0 = Clock::now();
  KeyframeMapConfig map_config;
  map_config.resolution_m = config.localizer.map_resolution_m;
  const localizer::OccupancyGrid grid =
      keyframe_map(d.log, split_keyframes(d.keyframes).map, map_config, d.keyframes_path);
  const localizer::GlobalLocalizer global(grid, config.localizer.config.field, config.localizer.config.csm,
                                          config.search);
  r.precompute_ms = ms_since(t0);
  std::vector<std::size_t> queries;
  for (std::size_t k = 1; k < d.keyframes.size(); k += 2) queries.push_back(k);
  r.queries = queries.size();
  for (const int history : config.histories) {
    RelocalizeRun run;
    run.history = history;
    std::vector<double> ms;
    std::size_t found = 0, ambiguous = 0, success = 0, wrong = 0;
    for (const std::size_t k : queries) {
      const QueryRecord rec = locate_query(d, k, history, global, config);
      ms.push_back(rec.ms);
      found += rec.verdict == "found";
      ambiguous += rec.verdict == "ambiguous";
      success += rec.outcome == "success";
      wrong += rec.outcome == "wrong";
      r.per_query.push_back(rec);
    }
    const double n = std::max<double>(1.0, double(queries.size()));
    run.found_rate = double(found) / n;
    run.ambiguous_rate = double(ambiguous) / n;
    run.success_rate = double(success) / n;
    run.wrong_rate = double(wrong) / n;
    run.median_ms_per_query = median(ms);
    run.mean_ms_per_query = mean(ms);
    r.runs.push_back(run);
  }
  return r;
}

Json relocalize_bench_json(const RelocalizeBenchResult& r) {
  Json j = Json::object();
  j["dataset"] = r.dataset;
  j["queries"] = r.queries;
  j["precompute_ms"] = r.precompute_ms;
  Json runs = Json::object();
  for (const RelocalizeRun& run : r.runs) {
    Json m = Json::object();
    m["found_rate"] = run.found_rate;
    m["ambiguous_rate"] = run.ambiguous_rate;
    m["success_rate"] = run.success_rate;
    m["wrong_rate"] = run.wrong_rate;
    m["median_ms_per_query"] = run.median_ms_per_query;
    m["mean_ms_per_query"] = run.mean_ms_per_query;
    runs[std::to_string(run.history)] = m;
  }
  j["runs"] = runs;
  return j;
}

std::string relocalize_bench_table(const RelocalizeBenchResult& r) {
  char line[256];
  std::snprintf(line, sizeof line, "global relocalization on %s: %zu queries, precompute %.1f ms\n", r.dataset.c_str(),
                r.queries, r.precompute_ms);
  std::string out = line;
  std::snprintf(line, sizeof line, "%-8s %9s %10s %9s %9s %11s %11s\n", "history", "found", "ambiguous", "success",
                "wrong", "median ms", "mean ms");
  out += line;
  for (const RelocalizeRun& run : r.runs) {
    std::snprintf(line, sizeof line, "%-8d %8.1f%% %9.1f%% %8.1f%% %8.1f%% %11.2f %11.2f\n", run.history,
                  100.0 * run.found_rate, 100.0 * run.ambiguous_rate, 100.0 * run.success_rate, 100.0 * run.wrong_rate,
                  run.median_ms_per_query, run.mean_ms_per_query);
    out += line;
  }
  return out;
}

}  // namespace hallway::harness
