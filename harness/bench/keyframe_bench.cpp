#include "harness/bench/keyframe_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "harness/bench/csm_timings.h"
#include "harness/eval/metrics.h"
#include "harness/replay/keyframe_map.h"
#include "harness/run/stopwatch.h"
#include "localizer/correlative_scan_matcher.h"
#include "localizer/icp_matcher.h"
#include "localizer/likelihood_field.h"

namespace hallway::harness {
namespace {

using localizer::Pose2;

// A match's pose and what --per-query reports of it: the matcher's score and whether it matched.
struct MatchOutcome {
  Pose2 pose;
  double score = 0.0;
  bool ok = false;
};
using MatchFn = std::function<MatchOutcome(const KeyframeQuery&)>;

struct BenchMatcher {
  MatchFn match;
  double build_ms = 0.0;                                         // the matcher's own tables
  std::shared_ptr<const localizer::CorrelativeScanMatcher> csm;  // set for csm: the oracle and the breakdown
};

BenchMatcher make_bench_matcher(const std::string& name, const localizer::LikelihoodField& field,
                                const KeyframeBenchConfig& config) {
  const auto t0 = Clock::now();
  BenchMatcher b;
  if (name == "csm") {
    auto m = std::make_shared<const localizer::CorrelativeScanMatcher>(field, config.localizer.config.csm);
    b.match = [m](const KeyframeQuery& q) {
      const localizer::CsmResult r = m->match(*q.scan, q.predicted, {&q.prior_covariance});
      return MatchOutcome{r.pose, r.score, r.ok};
    };
    b.csm = m;
  } else if (name == "icp") {
    auto m = std::make_shared<const localizer::IcpMatcher>(field, config.localizer.config.icp);
    b.match = [m](const KeyframeQuery& q) {
      const localizer::IcpResult r = m->match(*q.scan, q.predicted);
      return MatchOutcome{r.pose, r.inlier_rate, r.ok};
    };
  } else {
    throw std::invalid_argument("unknown bench matcher '" + name + "'");
  }
  b.build_ms = ms_since(t0);
  return b;
}

// Runs the timed loop config.repeat times; returns the outcomes and times of the last loop and the
// median of the loops' medians and means.
BenchRow time_matcher(const std::string& name, const BenchMatcher& matcher, const std::vector<KeyframeQuery>& queries,
                      const KeyframeBenchConfig& config, std::vector<MatchOutcome>& outcomes, std::vector<double>& ms) {
  std::vector<double> medians, means;
  for (int rep = 0; rep < std::max(1, config.repeat); ++rep) {
    ms.clear();
    outcomes.clear();
    for (const KeyframeQuery& q : queries) {
      const auto t0 = Clock::now();
      outcomes.push_back(matcher.match(q));
      ms.push_back(ms_since(t0));
    }
    medians.push_back(median(ms));
    means.push_back(mean(ms));
  }
  BenchRow row;
  row.name = name;
  row.median_ms_per_match = median(medians);
  row.mean_ms_per_match = median(means);
  return row;
}

// The oracle on evenly spaced queries, with the matcher timed on the same ones, and the mean time
// of each phase of a match over every query (one profiled loop, after the timed ones).
OracleComparison compare_with_oracle(const localizer::CorrelativeScanMatcher& m,
                                     const std::vector<KeyframeQuery>& queries, int count) {
  OracleComparison c;
  std::vector<double> oracle_ms, matcher_ms;
  const std::size_t stride = std::max<std::size_t>(1, queries.size() / std::size_t(std::max(1, count)));
  for (std::size_t i = 0; i < queries.size() && c.queries < std::size_t(count); i += stride, ++c.queries) {
    const KeyframeQuery& q = queries[i];
    auto t0 = Clock::now();
    const localizer::CsmResult fast = m.match(*q.scan, q.predicted, {&q.prior_covariance});
    matcher_ms.push_back(ms_since(t0));
    t0 = Clock::now();
    const localizer::CsmResult oracle = m.match_exhaustive(*q.scan, q.predicted, {&q.prior_covariance});
    oracle_ms.push_back(ms_since(t0));
    c.equal += fast.lattice_pose.x == oracle.lattice_pose.x && fast.lattice_pose.y == oracle.lattice_pose.y &&
               fast.lattice_pose.theta == oracle.lattice_pose.theta;
  }
  c.median_ms = median(oracle_ms);
  c.matcher_median_ms = median(matcher_ms);
  return c;
}

localizer::CsmTimings mean_breakdown(const localizer::CorrelativeScanMatcher& m,
                                     const std::vector<KeyframeQuery>& queries) {
  TimingMean timing;
  for (const KeyframeQuery& q : queries) {
    localizer::MatchOptions options{&q.prior_covariance};
    options.profile = true;
    timing.add(m.match(*q.scan, q.predicted, options).timings);
  }
  return timing.mean();
}

// The --per-query rows of one matcher: its last timed loop, query by query.
void add_query_records(const std::string& name, const std::vector<KeyframeQuery>& queries,
                       const std::vector<MatchOutcome>& outcomes, const std::vector<double>& ms,
                       const KeyframeBenchConfig& config, std::vector<QueryRecord>& out) {
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const KeyframeQuery& q = queries[i];
    QueryRecord rec;
    rec.run = name;
    rec.keyframe = q.keyframe;
    rec.scan_index = q.scan_index;
    rec.stamp_s = q.stamp_s;
    rec.has_start = true;
    rec.start = q.predicted;
    rec.reference = q.reference;
    rec.result = outcomes[i].pose;
    rec.score = outcomes[i].score;
    rec.verdict = outcomes[i].ok ? "ok" : "failed";
    const Pose2& p = outcomes[i].pose;
    const bool success = std::hypot(p.x - q.reference.x, p.y - q.reference.y) < config.success_translation_m &&
                         localizer::rad_to_deg(std::abs(localizer::wrap_angle(p.theta - q.reference.theta))) <
                             localizer::rad_to_deg(config.success_rotation_rad);
    rec.outcome = success ? "success" : "miss";
    rec.farthest_range_m = farthest_range_m(*q.scan);
    rec.ms = ms[i];
    out.push_back(rec);
  }
}

}  // namespace

LocalizerBlock keyframe_bench_localizer() {
  LocalizerBlock b;
  b.config.csm.linear_window_m = 0.5;
  b.config.csm.angular_window_rad = localizer::deg_to_rad(15.0);
  return b;
}

const std::vector<std::string>& bench_matcher_names() {
  static const std::vector<std::string> names{"csm", "icp"};
  return names;
}

std::vector<KeyframeQuery> keyframe_queries(const Dataset& d, const localizer::FusionConfig& fusion) {
  std::vector<KeyframeQuery> queries;
  const double st = fusion.initial_translation_sigma_m, sr = fusion.initial_rotation_sigma_rad;
  for (std::size_t k = 1; k < d.keyframes.size(); k += 2) {
    const Keyframe& prev = d.keyframes[k - 1];
    const Keyframe& cur = d.keyframes[k];
    const Pose2 odometry = between(d.log.scans.at(prev.scan_index).odom, d.log.scans.at(cur.scan_index).odom);
    const localizer::GaussianPose start{prev.pose, Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal()};
    const localizer::GaussianPose predicted =
        localizer::propagate(start, odometry, localizer::odometry_increment_covariance(odometry, fusion.odometry));
    KeyframeQuery q;
    q.keyframe = k;
    q.scan = &d.log.scans.at(cur.scan_index).scan;
    q.predicted = predicted.pose;
    q.reference = cur.pose;
    q.prior_covariance = predicted.covariance;
    q.scan_index = cur.scan_index;
    q.stamp_s = cur.stamp_s;
    queries.push_back(q);
  }
  return queries;
}

MatchScore score_matches(const std::vector<Pose2>& poses, const std::vector<KeyframeQuery>& queries,
                         const KeyframeBenchConfig& config) {
  std::vector<Pose2> reference;
  for (const KeyframeQuery& q : queries) reference.push_back(q.reference);
  const PoseErrors e = pose_errors(poses, reference);
  MatchScore s;
  std::size_t success = 0;
  const double max_deg = localizer::rad_to_deg(config.success_rotation_rad);
  for (std::size_t i = 0; i < e.translation_m.size(); ++i)
    success += e.translation_m[i] < config.success_translation_m && e.rotation_deg[i] < max_deg ? 1 : 0;
  s.success_rate = e.translation_m.empty() ? 0.0 : double(success) / double(e.translation_m.size());
  s.translation_median_m = median(e.translation_m);
  s.translation_rmse_m = rmse(e.translation_m);
  s.rotation_median_deg = median(e.rotation_deg);
  s.rotation_rmse_deg = rmse(e.rotation_deg);
  return s;
}

KeyframeBenchResult run_keyframe_bench(const Dataset& d, const KeyframeBenchConfig& config) {
  KeyframeBenchResult r;
  r.dataset = d.name;
  r.localizer = config.localizer;
  const std::vector<KeyframeQuery> queries = keyframe_queries(d, config.localizer.config.fusion);
  r.queries = queries.size();
  const auto t0 = Clock::now();
  KeyframeMapConfig map_config;
  map_config.resolution_m = config.localizer.map_resolution_m;
  const localizer::OccupancyGrid grid =
      keyframe_map(d.log, split_keyframes(d.keyframes).map, map_config, d.keyframes_path);
  const localizer::LikelihoodField field = localizer::make_likelihood_field(grid, config.localizer.config.field);
  const double map_ms = ms_since(t0);
  for (const std::string& name : config.matchers) {
    const BenchMatcher matcher = make_bench_matcher(name, field, config);
    std::vector<MatchOutcome> outcomes;
    std::vector<double> ms;
    BenchRow row = time_matcher(name, matcher, queries, config, outcomes, ms);
    row.precompute_ms = map_ms + matcher.build_ms;
    std::vector<Pose2> poses;
    for (const MatchOutcome& o : outcomes) poses.push_back(o.pose);
    row.score = score_matches(poses, queries, config);
    add_query_records(name, queries, outcomes, ms, config, r.per_query);
    if (matcher.csm) {
      row.breakdown = mean_breakdown(*matcher.csm, queries);
      if (config.oracle_queries > 0) row.oracle = compare_with_oracle(*matcher.csm, queries, config.oracle_queries);
    }
    r.rows.push_back(row);
  }
  std::vector<Pose2> predicted;
  for (const KeyframeQuery& q : queries) predicted.push_back(q.predicted);
  BenchRow prediction;
  prediction.name = "prediction";
  prediction.score = score_matches(predicted, queries, config);
  r.rows.push_back(prediction);
  return r;
}

Json keyframe_bench_json(const KeyframeBenchResult& r) {
  Json j = Json::object();
  j["dataset"] = r.dataset;
  j["queries"] = r.queries;
  Json matchers = Json::object();
  for (const BenchRow& row : r.rows) {
    Json m = Json::object();
    m["success_rate"] = row.score.success_rate;
    m["translation_median_m"] = row.score.translation_median_m;
    m["translation_rmse_m"] = row.score.translation_rmse_m;
    m["rotation_median_deg"] = row.score.rotation_median_deg;
    m["rotation_rmse_deg"] = row.score.rotation_rmse_deg;
    if (row.median_ms_per_match) m["median_ms_per_match"] = *row.median_ms_per_match;
    if (row.mean_ms_per_match) m["mean_ms_per_match"] = *row.mean_ms_per_match;
    if (row.precompute_ms) m["precompute_ms"] = *row.precompute_ms;
    if (row.breakdown) m["breakdown_mean_ms"] = timings_json(*row.breakdown);
    if (row.oracle) {
      Json o = Json::object();
      o["queries"] = row.oracle->queries;
      o["oracle_median_ms"] = row.oracle->median_ms;
      o["matcher_median_ms"] = row.oracle->matcher_median_ms;
      o["speedup"] = row.oracle->median_ms / row.oracle->matcher_median_ms;
      o["equal_to_oracle"] = row.oracle->equal;
      m["oracle"] = o;
    }
    matchers[row.name] = m;
  }
  j["matchers"] = matchers;
  j["localizer_config"] = localizer_config_json(r.localizer);
  return j;
}

std::string keyframe_bench_table(const KeyframeBenchResult& r) {
  char line[256];
  std::snprintf(line, sizeof line, "keyframe-match protocol on %s: %zu queries\n", r.dataset.c_str(), r.queries);
  std::string out = line;
  std::snprintf(line, sizeof line, "%-12s %12s %12s %14s %9s %22s %22s\n", "matcher", "median ms", "mean ms",
                "precompute ms", "success", "translation med/RMSE m", "rotation med/RMSE deg");
  out += line;
  for (const BenchRow& row : r.rows) {
    auto opt = [](const std::optional<double>& v, const char* f) {
      char b[32];
      std::snprintf(b, sizeof b, f, v.value_or(0.0));
      return v ? std::string(b) : std::string("-");
    };
    std::snprintf(line, sizeof line, "%-12s %12s %12s %14s %8.1f%% %10.3f / %-9.3f %10.2f / %-9.2f\n", row.name.c_str(),
                  opt(row.median_ms_per_match, "%.3f").c_str(), opt(row.mean_ms_per_match, "%.3f").c_str(),
                  opt(row.precompute_ms, "%.1f").c_str(), 100.0 * row.score.success_rate,
                  row.score.translation_median_m, row.score.translation_rmse_m, row.score.rotation_median_deg,
                  row.score.rotation_rmse_deg);
    out += line;
  }
  for (const BenchRow& row : r.rows) {
    if (row.breakdown) out += row.name + ", mean ms per match: " + timings_text(*row.breakdown) + "\n";
    if (row.oracle) {
      std::snprintf(line, sizeof line,
                    "%s against the exhaustive oracle on %zu of the queries: %.3f ms vs %.3f ms, %.1fx faster, same "
                    "lattice pose on %zu/%zu\n",
                    row.name.c_str(), row.oracle->queries, row.oracle->matcher_median_ms, row.oracle->median_ms,
                    row.oracle->median_ms / row.oracle->matcher_median_ms, row.oracle->equal, row.oracle->queries);
      out += line;
    }
  }
  return out;
}

}  // namespace hallway::harness
