// The one writer of report.md and of the parts of metrics.json every source shares (a simulated run,
// simulate/scenario_report.h; a log replay, replay/replay_report.h). A source fills a ReportContent
// with the sections it has; the writer lays them out in one order: title and the source's intro,
// accuracy (eqs 11-13, the paper's Table 4) with the paper's claim as measured, the source's own
// sections (the relation metric of a replay), cost (Table 5), expectations, failed external
// localizers, figures.
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/eval/bounds.h"
#include "harness/formats/json.h"

namespace hallway::harness {

// One number for report.md with a printf format ("%.4f").
std::string format_number(const char* printf_format, double value);

struct AccuracyRow {
  std::string variant;
  double translation_m = 0.0;                                             // eq 11's RMSE
  double rotation_deg = 0.0;                                              // eq 12's RMSE
  std::optional<double> eq13_translation_percent, eq13_rotation_percent;  // against csm; "-" without
  double long_straight_rate = 0.0;
};

struct CostRow {
  std::string variant;
  double mean_ms = 0.0, median_ms = 0.0;  // time per pose
  double matching_rate = 0.0;             // average over the scans, 0..1
  double startup_s = 0.0;                 // the variant's start (an external's until ready), not in the above
};

struct ReportContent {
  std::string title;  // the "# " line
  std::string intro;  // the source's paragraphs: what ran, on what
  // Accuracy: the heading, the two RMSE columns' names, eq 13's printf format, the rows, rows the
  // source adds in markdown (the paper's), and the note under the table. No heading: no section
  // (a replay without a reference).
  std::string accuracy_heading;
  std::string translation_column, rotation_column;
  const char* eq13_format = "%.1f %%";
  std::vector<AccuracyRow> accuracy;
  std::string accuracy_extra_rows;
  std::string accuracy_note;
  std::string source_sections;  // markdown between accuracy and cost (empty: none)
  std::vector<CostRow> cost;
  std::string cost_extra_rows;
  std::string cost_note;
  std::string margin_note;  // how the bounds were set
  std::vector<Check> checks;
  bool passed = true;
  std::map<std::string, std::string> external_failures;  // variant -> why
  std::vector<std::string> figures;                      // PNG file names beside report.md
};

std::string report_markdown(const ReportContent& c);

// One sentence on the paper's claim as this source measured it: whether csm_linefit's eq 13 against
// csm is a decrease (the paper's claim) or an increase, in translation and rotation; empty without
// both.
std::string paper_claim_markdown(const std::optional<double>& translation_percent,
                                 const std::optional<double>& rotation_percent);

// metrics.json: the `eq13` block of a variant (baseline csm, the ratios in percent and their change
// from 100 %).
Json eq13_json(double translation_percent, const std::optional<double>& rotation_percent);

// The figures every variant reports whatever the source (Table 5, eq 13 and tracking health),
// appended to j in the order of the design's keys; M is VariantMetrics or ReplayVariantMetrics.
template <typename M>
void add_cost_json(Json& j, const M& m) {
  j["mean_ms_per_scan"] = m.mean_ms_per_scan;
  j["median_ms_per_scan"] = m.median_ms_per_scan;
  j["matching_rate"] = m.matching_rate;
  j["long_straight_rate"] = m.long_straight_rate;
  j["startup_wall_s"] = m.startup_wall_s;
  if (m.covariance) j["covariance"] = Json{{"poses", m.covariance->poses}, {"nees_mean", m.covariance->nees_mean}};
  if (m.eq13_translation_percent) j["eq13"] = eq13_json(*m.eq13_translation_percent, m.eq13_rotation_percent);
  Json t = Json::object();
  t["rejected_scans"] = m.tracking.rejected_scans;
  t["lost_episodes"] = m.tracking.lost_episodes;
  t["lost_scans"] = m.tracking.lost_scans;
  t["relocalizations"] = m.tracking.relocalizations;
  t["ended_lost"] = m.tracking.ended_lost;
  t["odometry_suspect_scans"] = m.tracking.odometry_suspect_scans;
  t["odometry_suspect_episodes"] = m.tracking.odometry_suspect_episodes;
  t["first_odometry_suspect_s"] =
      m.tracking.first_odometry_suspect_s ? Json(*m.tracking.first_odometry_suspect_s) : Json();
  if (m.tracking.first_fix_s)
    t["first_fix_s"] = std::isfinite(*m.tracking.first_fix_s) ? Json(*m.tracking.first_fix_s) : Json();
  j["tracking"] = t;
}

// metrics.json's closing keys of every source: `expect` (margin and checks), `external_failures`
// (only when some failed) and `passed`.
void add_outcome_json(Json& j, const std::string& margin_note, const std::vector<Check>& checks,
                      const std::map<std::string, std::string>& external_failures, bool passed);

}  // namespace hallway::harness
