// `hallway bench keyframes DATASET_DIR`: the keyframe-match protocol of
// ../shared/docs/keyframe-protocol.md, one fixed piece of work on which any scan matcher is timed
// and scored.
//
// Map: the scans of the even-numbered keyframes at their corrected poses, 0.05 m log-odds
// occupancy (keyframe_map.h), laser at the robot pose, no-returns at the log's maximum reading.
// Queries: every odd-numbered keyframe k, predicted as C(k-1) ⊕ (O(k-1)⁻¹ ⊕ O(k)) with O the
// odometry of the FLASER line at the keyframe's scan_index. Each matcher matches the query scan
// from the prediction (window ±0.5 m, ±15 deg where the matcher has one; --set changes it) and is scored against
// C(k): translation and rotation error, median and RMSE, success = below 0.10 m and 1.0 deg.
// Time: the match call only, one thread; the timed loop over all queries runs `repeat` times and
// the median (mean) reported is the median of the loops' medians (means). precompute_ms is the
// one-time cost: map, likelihood field and the matcher's own tables.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "harness/bench/per_query.h"
#include "harness/formats/dataset.h"
#include "harness/formats/json.h"
#include "harness/run/localizer_settings.h"
#include "localizer/correlative_scan_matcher.h"
#include "localizer/laser_scan.h"
#include "localizer/pose2.h"
#include "localizer/pose_fusion.h"

namespace hallway::harness {

struct KeyframeQuery {
  std::size_t keyframe = 0;  // its 0-based number in the keyframes file (odd)
  const localizer::LaserScan* scan = nullptr;
  localizer::Pose2 predicted;  // C(k-1) ⊕ (O(k-1)⁻¹ ⊕ O(k))
  localizer::Pose2 reference;  // C(k)
  // Eq 2's prior of the match: the covariance of the prediction, C(k-1) with the fusion config's
  // initial uncertainty propagated through the odometry increment with the odometry noise model.
  Eigen::Matrix3d prior_covariance = Eigen::Matrix3d::Zero();
  std::size_t scan_index = 0;  // the keyframe's scan in the log, and its stamp (--per-query)
  double stamp_s = 0.0;
};

std::vector<KeyframeQuery> keyframe_queries(const Dataset& d, const localizer::FusionConfig& fusion = {});

// The protocol's matcher settings: the defaults of the `localizer:` block but for the CSM window
// (±0.5 m, ±15 deg); `--set localizer.KEY=VALUE` changes them (the map's cell size, the likelihood
// field, csm.*, icp.*), and the bench JSON records them all under `localizer_config`.
LocalizerBlock keyframe_bench_localizer();

struct KeyframeBenchConfig {
  LocalizerBlock localizer = keyframe_bench_localizer();
  double success_translation_m = 0.10;  // success: error below this ...
  // 1 deg rounded to 9 digits, kept as every bench so far has counted with it (deg_to_rad(1.0) is
  // 5e-10 rad smaller).
  double success_rotation_rad = localizer::deg_to_rad(1.0);  // ... and below this
  int repeat = 3;                                            // timed loops
  std::vector<std::string> matchers = {"csm", "icp"};
  int oracle_queries = 20;  // csm: queries (evenly spaced) also matched by the exhaustive oracle; 0: none
};

// The matchers the bench knows: csm (CorrelativeScanMatcher), icp (IcpMatcher, point-to-line,
// no window: it iterates from the prediction).
const std::vector<std::string>& bench_matcher_names();

struct MatchScore {
  double success_rate = 0.0;  // 0-1
  double translation_median_m = 0.0;
  double translation_rmse_m = 0.0;
  double rotation_median_deg = 0.0;
  double rotation_rmse_deg = 0.0;
};

MatchScore score_matches(const std::vector<localizer::Pose2>& poses, const std::vector<KeyframeQuery>& queries,
                         const KeyframeBenchConfig& config);

// The exhaustive oracle on the same queries in the same run (csm): its time, and how often the
// matcher's pose equals the oracle's.
struct OracleComparison {
  std::size_t queries = 0;
  double median_ms = 0.0;
  double matcher_median_ms = 0.0;  // the matcher on those same queries
  std::size_t equal = 0;
};

struct BenchRow {
  std::string name;  // a matcher, or "prediction"
  MatchScore score;
  std::optional<double> median_ms_per_match;  // absent for the prediction
  std::optional<double> mean_ms_per_match;
  std::optional<double> precompute_ms;
  std::optional<OracleComparison> oracle;          // csm
  std::optional<localizer::CsmTimings> breakdown;  // csm: mean ms per match in each phase
};

struct KeyframeBenchResult {
  std::string dataset;
  LocalizerBlock localizer;  // the settings the matchers ran with
  std::size_t queries = 0;
  std::vector<BenchRow> rows;          // the matchers in the order asked, then "prediction"
  std::vector<QueryRecord> per_query;  // every matcher's queries of its last timed loop, in order
};

KeyframeBenchResult run_keyframe_bench(const Dataset& d, const KeyframeBenchConfig& config);

// {"dataset", "queries", "matchers": {"<name>": {...}, "prediction": {...}}} (the protocol's keys),
// then "localizer_config" (localizer_config_json).
Json keyframe_bench_json(const KeyframeBenchResult& r);
std::string keyframe_bench_table(const KeyframeBenchResult& r);

}  // namespace hallway::harness
