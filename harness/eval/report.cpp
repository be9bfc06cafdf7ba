#include "harness/eval/report.h"

#include <cstdio>

namespace hallway::harness {

std::string paper_claim_markdown(const std::optional<double>& translation_percent,
                                 const std::optional<double>& rotation_percent) {
  if (!translation_percent || !rotation_percent) return "";
  auto word = [](double p) { return p < 100.0 ? "better than" : (p > 100.0 ? "worse than" : "the same as"); };
  char line[400];
  std::snprintf(line, sizeof line,
                "**The paper's claim, as measured here:** `csm_linefit` is %s `csm` in translation (eq 13 %.1f %%) "
                "and %s `csm` in rotation (%.1f %%); the paper reports a decrease in both (72.7 %% / 74.2 %%).\n\n",
                word(*translation_percent), *translation_percent, word(*rotation_percent), *rotation_percent);
  return line;
}

Json variant_json(const VariantMetrics& m) {
  Json j = Json::object();
  j["rmse_translation_m"] = m.rmse_translation_m;
  j["rmse_rotation_deg"] = m.rmse_rotation_deg;
  add_cost_json(j, m);
  if (m.kidnap) {
    const KidnapMetrics& k = *m.kidnap;
    auto opt = [](const std::optional<double>& v) { return v ? Json(*v) : Json(); };
    Json kj = Json::object();
    kj["events"] = k.events;
    kj["detected"] = k.detected;
    kj["recovered"] = k.recovered;
    kj["recovered_in_2s"] = k.recovered_in_2s;
    kj["median_detection_s"] = opt(k.median_detection_s());
    kj["median_recovery_s"] = opt(k.median_recovery_s());
    kj["longest_confident_wrong_s"] = k.longest_confident_wrong_s;
    kj["longest_wrong_fix_s"] = k.longest_wrong_fix_s;
    kj["rmse_tracking_translation_m"] = opt(m.rmse_tracking_translation_m);
    kj["rmse_tracking_rotation_deg"] = opt(m.rmse_tracking_rotation_deg);
    j["kidnap"] = kj;
  }
  return j;
}

Json eq13_json(double translation_percent, const std::optional<double>& rotation_percent) {
  Json e = Json::object();
  e["baseline"] = "csm";
  e["translation_percent"] = translation_percent;
  e["rotation_percent"] = rotation_percent ? Json(*rotation_percent) : Json();
  e["translation_change_percent"] = translation_percent - 100.0;
  e["rotation_change_percent"] = rotation_percent ? Json(*rotation_percent - 100.0) : Json();
  return e;
}

Json expect_json(const std::string& margin_note, const std::vector<Check>& checks) {
  Json e = Json::object();
  e["margin"] = margin_note;
  Json list = Json::array();
  for (const auto& c : checks) {
    Json j = Json::object();
    j["what"] = c.what;
    j["value"] = c.ran ? Json(c.value) : Json();
    j["bound"] = c.bound;
    j["ran"] = c.ran;
    j["passed"] = c.passed;
    list.push_back(j);
  }
  e["checks"] = list;
  return e;
}

std::string format_number(const char* printf_format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, value);
  return buf;
}

Json metrics_json(const ScenarioResult& r, const Expectations& expect) {
  Json j = Json::object();
  j["scenario"] = r.name;
  j["source"] = "simulation";
  j["scans"] = r.seeds.empty() ? 0ul : r.seeds.front().scans;
  Json seeds = Json::array();
  for (const auto& s : r.seeds) seeds.push_back(Json(static_cast<unsigned long long>(s.seed)));
  j["seeds"] = seeds;
  Json variants = Json::object();
  for (const auto& name : r.variants)
    if (const auto it = r.mean.find(name); it != r.mean.end()) variants[name] = variant_json(it->second);
  j["variants"] = variants;
  Json per_seed = Json::object();
  for (std::size_t i = 0; i < r.seeds.size(); ++i) {
    Json s = Json::object();
    s["scans"] = r.seeds[i].scans;
    Json v = Json::object();
    for (const auto& name : r.variants) v[name] = variant_json(r.seeds[i].variants.at(name));
    s["variants"] = v;
    if (i < r.runs.size()) {
      const RunRecord& run = r.runs[i];
      Json sim = Json::object();
      sim["simulated_s"] = run.sim_time_s;
      sim["route_finished"] = run.route_finished;
      sim["waypoints_reached"] = run.waypoints_reached;
      sim["waypoints"] = run.waypoint_count;
      sim["source_wall_s"] = run.source_wall_time_s;
      sim["wall_s"] = run.wall_time_s;
      s["simulation"] = sim;
    }
    per_seed[std::to_string(r.seeds[i].seed)] = s;
  }
  j["per_seed"] = per_seed;
  j["expect"] = expect_json(expect.margin_note, r.checks);
  add_external_failures_json(j, r.external_failures);
  j["passed"] = r.passed;
  return j;
}

void add_external_failures_json(Json& j, const std::map<std::string, std::string>& failures) {
  if (failures.empty()) return;
  Json f = Json::object();
  for (const auto& [name, why] : failures) f[name] = why;
  j["external_failures"] = f;
}

std::string external_failures_markdown(const std::map<std::string, std::string>& failures) {
  if (failures.empty()) return "";
  std::string md = "## External localizers that FAILED\n\nLeft out of every table above.\n\n";
  for (const auto& [name, why] : failures) md += "- " + name + ": " + why + "\n";
  return md + "\n";
}

std::string expect_markdown(const std::string& margin_note, const std::vector<Check>& checks, bool passed) {
  if (checks.empty()) return "";
  std::string md = "## Expectations (" + std::string(passed ? "all held" : "FAILED") + ")\n\n";
  if (!margin_note.empty()) md += margin_note + "\n\n";
  md += "| check | value | bound | result |\n|---|---:|---:|---|\n";
  for (const auto& c : checks)
    md += "| " + c.what + " | " + (c.ran ? format_number("%.4f", c.value) : "not run") + " | " +
          format_number("%.4f", c.bound) + " | " +
          (!c.ran     ? "skipped"
           : c.passed ? "ok"
                      : "FAILED") +
          " |\n";
  return md + "\n";
}

std::string report_markdown(const ScenarioResult& r, const Expectations& expect) {
  std::string md = "# " + r.name + "\n\n";
  if (!r.description.empty()) md += r.description + "\n\n";
  md += "Seeds:";
  for (const auto& s : r.seeds) md += " " + std::to_string(s.seed);
  md += "; scans per run: " + std::to_string(r.seeds.empty() ? 0 : r.seeds.front().scans);
  md += r.seeds.size() > 1 ? ". Figures below are means over the seeds.\n\n" : ".\n\n";
  md += "## Accuracy (eqs 11-13; the paper's Table 4)\n\n";
  md +=
      "| variant | RMSE translation [m] (eq 11) | RMSE rotation [deg] (eq 12) | eq 13 translation vs csm | "
      "eq 13 rotation vs csm | judged long straight |\n";
  md += "|---|---:|---:|---:|---:|---:|\n";
  for (const auto& name : r.variants) {
    const auto it = r.mean.find(name);
    if (it == r.mean.end()) continue;
    const VariantMetrics& m = it->second;
    md += "| " + name + " | " + format_number("%.4f", m.rmse_translation_m) + " | " +
          format_number("%.3f", m.rmse_rotation_deg) + " | " +
          (m.eq13_translation_percent ? format_number("%.1f %%", *m.eq13_translation_percent) : "-") + " | " +
          (m.eq13_rotation_percent ? format_number("%.1f %%", *m.eq13_rotation_percent) : "-") + " | " +
          format_number("%.1f %%", 100.0 * m.long_straight_rate) + " |\n";
  }
  md +=
      "\nEq 13 is the sum of the variant's per-pose errors over the sum of `csm`'s (100 % = no change; the "
      "paper's Table 4 reports a 27.29 % / 25.82 % decrease, i.e. 72.7 % / 74.2 %).\n\n";
  if (const auto it = r.mean.find("csm_linefit"); it != r.mean.end())
    md += paper_claim_markdown(it->second.eq13_translation_percent, it->second.eq13_rotation_percent);
  md += "## Cost (the paper's Table 5)\n\n";
  md += "| variant | mean time per pose | median time per pose | average matching rate |\n|---|---:|---:|---:|\n";
  for (const auto& name : r.variants) {
    const auto it = r.mean.find(name);
    if (it == r.mean.end()) continue;
    const VariantMetrics& m = it->second;
    md += "| " + name + " | " + format_number("%.3f ms", m.mean_ms_per_scan) + " | " +
          format_number("%.3f ms", m.median_ms_per_scan) + " | " + format_number("%.2f %%", 100.0 * m.matching_rate) +
          " |\n";
  }
  md +=
      "\nTime per pose is the wall time of the variant's update on one core; the matching rate is the share of "
      "scan endpoints within one cell of an occupied cell at the estimate.\n\n";
  md += expect_markdown(expect.margin_note, r.checks, r.passed);
  md += external_failures_markdown(r.external_failures);
  if (!r.figures.empty()) {
    md += "## Figures\n\n";
    for (const auto& f : r.figures) md += "![" + f + "](" + f + ")\n\n";
  }
  return md;
}

}  // namespace hallway::harness
