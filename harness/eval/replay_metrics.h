// Scoring of a log replay (docs/replay.md "Protocol for real logs"): eqs 11-12 at the held-out keyframes
// (APE against their corrected poses, in the keyframes' map frame, no alignment: the replay starts
// at the first keyframe's corrected pose), eq 13 against `csm` on the same keyframes, the relation
// metric of Kümmerle et al. 2009 over the benchmark relations, time per pose and matching rate
// over every replayed scan (Table 5). Their bounds: bounds.h.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/eval/agreement.h"
#include "harness/eval/metrics.h"
#include "harness/eval/relation_metric.h"
#include "harness/formats/dataset.h"
#include "harness/run/run_record.h"

namespace hallway::harness {

struct ReplayVariantMetrics {
  ApeResult ape;  // eqs 11-12 at the held-out keyframes
  // eq 13 at the held-out keyframes: Σ errors of this variant / Σ errors of csm, percent.
  std::optional<double> eq13_translation_percent;
  std::optional<double> eq13_rotation_percent;
  RelationMetric relations;  // per-relation error lists dropped after scoring
  double mean_ms_per_scan = 0.0;
  double median_ms_per_scan = 0.0;
  double matching_rate = 0.0;       // mean over the replayed scans
  double long_straight_rate = 0.0;  // fraction of the replayed scans judged long straight
  double startup_wall_s = 0.0;      // the variant's start (an external's start-up)
  TrackingHealth tracking;
  std::optional<CovarianceConsistency> covariance;  // NEES at the held-out keyframes, where reported
  std::size_t keyframes_scored = 0;  // held-out keyframes in its APE (from its first fix without a start pose)
  // false in a replay without a reference (--map): APE, relations and eq 13 are not measured.
  bool referenced = true;
  std::map<std::string, TrackAgreement> agreement;  // against every other variant but odometry
};

struct ReplayScore {
  std::map<std::string, ReplayVariantMetrics> variants;
  std::size_t held_out = 0;  // keyframes scored (those inside the replay)
  std::size_t relations_scored = 0;
  std::size_t relations_excluded = 0;  // a scan outside the replay (before the first keyframe)
};

// The estimate of a track at every source scan index; scans outside the replay get the identity.
std::vector<localizer::Pose2> poses_by_scan_index(const RunRecord& run, const VariantTrack& track);

// The relations whose two scans were both replayed, in the order given: those score_replay scores
// (a variant without a start pose only those from its first fix on).
std::vector<Relation> scored_relations(const RunRecord& run, const std::vector<Relation>& relations);

// Scores every track of the replay. held_out: the keyframes scored by APE; relations: all of the
// dataset's, those reaching outside the replayed scans are counted as excluded, not scored.
ReplayScore score_replay(const RunRecord& run, const std::vector<Keyframe>& held_out,
                         const std::vector<Relation>& relations, const std::string& baseline = "csm");

// The figures a `--expect` bound can name (docs/replay.md): ape_rmse_translation_m, ape_rmse_rotation_deg,
// relations_count, relations_translation_mean_m, relations_translation_std_m,
// relations_rotation_mean_deg, relations_rotation_std_deg, matching_rate,
// eq13_translation_percent, eq13_rotation_percent, tracking_*, agreement_rms_translation_m (the
// largest RMS distance to another variant's track). Absent (nullopt) for an unknown name, an eq 13
// figure without a baseline, a figure of the reference in a replay without one, and agreement with
// no other variant.
const std::vector<std::string>& replay_metric_names();
std::optional<double> replay_metric(const ReplayVariantMetrics& m, const std::string& name);
// Whether the figure is measured against the reference (APE, relations, eq 13).
bool replay_metric_needs_reference(const std::string& name);
// Whether the figure may be absent from a variant that ran (eq 13's percentages: csm, their
// baseline, did not run, or the variant is csm); any other absent figure was not measured.
bool replay_metric_absent_by_rule(const std::string& name);

}  // namespace hallway::harness
