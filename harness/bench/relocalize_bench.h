// `hallway bench relocalize DATASET_DIR [--history K[,K...]]`: global localization
// (localizer/global_localization.h) on the keyframe protocol's map and queries
// (../shared/docs/keyframe-protocol.md), with no prediction. Map: the even keyframes, as for
// `bench keyframes`. Queries: the odd keyframes; each is matched over the whole map at every
// heading (localizer::GlobalLocalizer). With history K the query is the keyframe's scan and the K
// scans before it in the log, joined by their odometry into one rigid cloud
// (localizer::query_cloud); the refined pose is that of the keyframe's scan.
//
// Scored against the corrected pose C(k): found / ambiguous (the verdict), success = found and
// within 0.10 m and 1 deg, wrong = found and farther than 0.5 m or 5 deg. Time: the locate call
// (search and refinement), one thread, median and mean over the queries of one loop;
// precompute_ms is the map, the likelihood fields and the search tables, once.
#pragma once

#include <string>
#include <vector>

#include "harness/bench/per_query.h"
#include "harness/formats/dataset.h"
#include "harness/formats/json.h"
#include "harness/run/localizer_settings.h"
#include "localizer/global_localization.h"
#include "localizer/pose2.h"

namespace hallway::harness {

struct RelocalizeBenchConfig {
  LocalizerBlock localizer;  // map cell size, fine likelihood field and CSM of the refinement
  localizer::GlobalSearchConfig search;
  std::vector<int> histories = {0, 10};
  double success_translation_m = 0.10;
  // 1 and 5 deg rounded to 9 digits, kept as every bench so far has counted with them.
  double success_rotation_rad = localizer::deg_to_rad(1.0);
  double wrong_translation_m = 0.5;
  double wrong_rotation_rad = localizer::deg_to_rad(5.0);
};

struct RelocalizeRun {
  int history = 0;
  double found_rate = 0.0, ambiguous_rate = 0.0, success_rate = 0.0, wrong_rate = 0.0;
  double median_ms_per_query = 0.0, mean_ms_per_query = 0.0;
};

struct RelocalizeBenchResult {
  std::string dataset;
  std::size_t queries = 0;
  double precompute_ms = 0.0;
  std::vector<RelocalizeRun> runs;
  std::vector<QueryRecord> per_query;  // run "history K", every query, in order (--per-query)
};

RelocalizeBenchResult run_relocalize_bench(const Dataset& d, const RelocalizeBenchConfig& config);
// {"dataset", "queries", "precompute_ms", "runs": {"<K>": {found_rate, ambiguous_rate,
// success_rate, wrong_rate, median_ms_per_query, mean_ms_per_query}}}
Json relocalize_bench_json(const RelocalizeBenchResult& r);
std::string relocalize_bench_table(const RelocalizeBenchResult& r);

}  // namespace hallway::harness
