#include "harness/bench/bench.h"

#include <chrono>
#include <cstdio>
#include <random>

#include "harness/bench/csm_timings.h"
#include "harness/eval/metrics.h"
#include "harness/formats/json.h"
#include "harness/formats/staged_dir.h"
#include "harness/run/localizer_settings.h"
#include "harness/run/stopwatch.h"
#include "harness/simulate/scenario.h"
#include "localizer/correlative_scan_matcher.h"
#include "sim/simulation.h"

namespace hallway::harness {
namespace {

struct Sample {
  localizer::LaserScan scan;
  localizer::Pose2 truth;
  localizer::Pose2 predicted;
};

// The paper's datasets have 180 beams 1 deg apart from -90 deg: every other LMS111 beam inside ±90 deg.
localizer::LaserScan to_180_beams(const localizer::LaserScan& s) {
  localizer::LaserScan out = s;
  out.ranges_m.clear();
  const double step = localizer::deg_to_rad(1.0);
  out.angle_min_rad = -localizer::kPi / 2;
  out.angle_increment_rad = step;
  for (int k = 0; k < 180; ++k) {
    const double bearing = out.angle_min_rad + k * step;
    const long i = std::lround((bearing - s.angle_min_rad) / s.angle_increment_rad);
    out.ranges_m.push_back(i >= 0 && i < long(s.ranges_m.size()) ? s.ranges_m[std::size_t(i)] : float(s.range_max_m));
  }
  return out;
}

// Scans spread over the whole route, each predicted from the truth with an odometry-like error
// well inside the window.
std::vector<Sample> collect(const Scenario& sc, int count) {
  sim::Simulation simulation(sc.world, sc.sim, sc.seeds.front());
  std::vector<Sample> all;
  sim::Reading r;
  while (simulation.next(r))
    if (r.kind == sim::Reading::Kind::kScan) all.push_back({*r.scan, r.truth, r.truth});
  std::vector<Sample> picked;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> dxy(-0.1, 0.1), dth(-0.03, 0.03);
  const double stride = double(all.size()) / double(count);
  for (int k = 0; k < count && !all.empty(); ++k) {
    Sample s = all[std::min(all.size() - 1, std::size_t(k * stride))];
    s.predicted = {s.truth.x + dxy(rng), s.truth.y + dxy(rng), s.truth.theta + dth(rng)};
    picked.push_back(s);
  }
  return picked;
}

struct Timing {
  double median_ms = 0.0;
  double mean_ms = 0.0;
  double candidates = 0.0;
  double rmse_m = 0.0;
};

template <typename Match>
Timing time_matches(const std::vector<Sample>& samples, int limit, int repeat, Match match) {
  std::vector<double> medians, means;
  Timing t;
  for (int rep = 0; rep < repeat; ++rep) {
    std::vector<double> ms, err;
    double cand = 0.0;
    for (int i = 0; i < int(samples.size()) && i < limit; ++i) {
      const auto t0 = Clock::now();
      const localizer::CsmResult r = match(samples[std::size_t(i)]);
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      cand += double(r.candidates);
      err.push_back(std::hypot(r.pose.x - samples[std::size_t(i)].truth.x, r.pose.y - samples[std::size_t(i)].truth.y));
    }
    medians.push_back(median(ms));
    means.push_back(mean(ms));
    t.candidates = cand / double(ms.size());
    t.rmse_m = rmse(err);
  }
  t.median_ms = median(medians);
  t.mean_ms = median(means);
  return t;
}

// One beam count's figures: the timed matches, the oracle on the first oracle_scans, their
// agreement, and the profiled phases; printed as a table row and returned as JSON.
Json bench_beam_set(const std::vector<Sample>& set, const CsmBenchOptions& bench,
                    const localizer::CorrelativeScanMatcher& matcher) {
  const int beams = int(set.front().scan.ranges_m.size());
  auto fast = [&](const Sample& s) { return matcher.match(s.scan, s.predicted); };
  auto oracle = [&](const Sample& s) { return matcher.match_exhaustive(s.scan, s.predicted); };
  const Timing tf = time_matches(set, bench.scans, bench.repeat, fast);
  const Timing to = time_matches(set, bench.oracle_scans, 1, oracle);
  // Exactness on the same scans: the multi-resolution pose equals the oracle's.
  int equal = 0;
  for (int i = 0; i < int(set.size()) && i < bench.oracle_scans; ++i) {
    const auto a = fast(set[std::size_t(i)]), o = oracle(set[std::size_t(i)]);
    equal += (a.pose.x == o.pose.x && a.pose.y == o.pose.y && a.pose.theta == o.pose.theta) ? 1 : 0;
  }
  std::printf("%-8d %-22s %12.3f %12.3f %14.0f %10.4f\n", beams, "multi-resolution", tf.median_ms, tf.mean_ms,
              tf.candidates, tf.rmse_m);
  std::printf("%-8d %-22s %12.3f %12.3f %14.0f %10.4f\n", beams, "exhaustive (oracle)", to.median_ms, to.mean_ms,
              to.candidates, to.rmse_m);
  std::printf("%-8d speed-up over the oracle %.1fx; same pose as the oracle on %d/%d scans\n", beams,
              to.median_ms / tf.median_ms, equal, std::min(int(set.size()), bench.oracle_scans));
  // Where the time goes: one profiled pass over the timed scans, mean ms per match per phase.
  TimingMean timing;
  for (int i = 0; i < int(set.size()) && i < bench.scans; ++i) {
    localizer::MatchOptions options;
    options.profile = true;
    timing.add(matcher.match(set[std::size_t(i)].scan, set[std::size_t(i)].predicted, options).timings);
  }
  std::printf("%-8d mean ms per match: %s\n", beams, timings_text(timing.mean()).c_str());
  Json j = Json::object();
  j["median_ms"] = tf.median_ms;
  j["mean_ms"] = tf.mean_ms;
  j["candidates"] = tf.candidates;
  j["oracle_median_ms"] = to.median_ms;
  j["oracle_candidates"] = to.candidates;
  j["speedup"] = to.median_ms / tf.median_ms;
  j["equal_to_oracle"] = equal;
  j["oracle_scans"] = std::min(int(set.size()), bench.oracle_scans);
  j["breakdown_mean_ms"] = timings_json(timing.mean());
  return j;
}

// The windows the options set obey the scenarios' limit on a search, and the exhaustive oracle
// (every pose of the window, every beam, each of --oracle-scans scans) stays within kMaxOracleWork
// beam evaluations, about 3 times the default bench's (4e10 ran past 2 minutes): a window of ±5 m and ±180 deg would
// otherwise run for hours.
void check_bench_work(const Scenario& sc, const CsmBenchOptions& bench) {
  if (const std::string problem = search_work_problem(sc.map_resolution_m, sc.localizer); !problem.empty())
    throw config::UsageError("bench csm: --linear-window-m, --angular-window-deg: " + problem);
  constexpr double kMaxOracleWork = 1e10;
  const double work = localizer::csm_window_poses(sc.localizer.csm, sc.localizer.csm.linear_window_m,
                                                  sc.localizer.csm.angular_window_rad, sc.map_resolution_m) *
                      double(sc.sim.lidar.beams()) * double(bench.oracle_scans);
  if (work > kMaxOracleWork) {
    char what[300];
    std::snprintf(what, sizeof what,
                  "bench csm: the exhaustive oracle would evaluate %.3g beam poses (window poses x %d beams x "
                  "--oracle-scans %d); at most %.0e: give fewer --oracle-scans or a smaller window",
                  work, sc.sim.lidar.beams(), bench.oracle_scans, kMaxOracleWork);
    throw config::UsageError(what);
  }
}

}  // namespace

int run_bench(const CsmBenchOptions& bench) {
  Scenario sc = load_scenario(bench.scenario);
  if (bench.linear_window_m >= 0.0) sc.localizer.csm.linear_window_m = bench.linear_window_m;
  if (bench.angular_window_deg >= 0.0)
    sc.localizer.csm.angular_window_rad = localizer::deg_to_rad(bench.angular_window_deg);
  check_bench_work(sc, bench);
  const auto grid = scenario_map(sc);
  const auto t0 = Clock::now();
  const auto field = localizer::make_likelihood_field(grid, sc.localizer.field);
  const localizer::CorrelativeScanMatcher matcher(field, sc.localizer.csm);
  const double precompute_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  std::fprintf(stderr, "bench: simulating %s for scans\n", sc.name.c_str());
  std::vector<Sample> samples = collect(sc, bench.scans);
  if (samples.empty())
    throw config::ConfigError(sc.name +
                              ": the scenario yields no scan to time (bench csm needs a route the robot drives)");
  std::vector<Sample> narrow = samples;
  for (auto& s : narrow) s.scan = to_180_beams(s.scan);

  Json out = Json::object();
  out["scenario"] = sc.name;
  out["scans"] = int(samples.size());
  out["precompute_ms"] = precompute_ms;
  std::printf(
      "csm on %s, %zu scans, median of %d timed loops; window ±%.2f m ±%.1f deg; map %dx%d cells, "
      "precompute %.1f ms\n",
      sc.name.c_str(), samples.size(), bench.repeat, sc.localizer.csm.linear_window_m,
      localizer::rad_to_deg(sc.localizer.csm.angular_window_rad), grid.width, grid.height, precompute_ms);
  std::printf("%-8s %-22s %12s %12s %14s %10s\n", "beams", "matcher", "median ms", "mean ms", "candidates", "rmse m");
  for (const auto* set : {&samples, &narrow})
    out["beams_" + std::to_string(set->front().scan.ranges_m.size())] = bench_beam_set(*set, bench, matcher);
  if (!bench.out.empty()) write_text_file(bench.out, dump_json(out));
  return 0;
}

}  // namespace hallway::harness
