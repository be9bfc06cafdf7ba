#include "harness/eval/report_writer.h"

#include <algorithm>
#include <cstdio>

namespace hallway::harness {

std::string format_number(const char* printf_format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, value);
  return buf;
}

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

namespace {

std::string accuracy_markdown(const ReportContent& c) {
  if (c.accuracy_heading.empty()) return "";  // a source without a reference
  std::string md = "## " + c.accuracy_heading + "\n\n";
  md += "| variant | " + c.translation_column + " | " + c.rotation_column +
        " | eq 13 translation vs csm | eq 13 rotation vs csm | judged long straight |\n";
  md += "|---|---:|---:|---:|---:|---:|\n";
  auto percent = [&](const std::optional<double>& v) { return v ? format_number(c.eq13_format, *v) : "-"; };
  for (const AccuracyRow& r : c.accuracy)
    md += "| " + r.variant + " | " + format_number("%.4f", r.translation_m) + " | " +
          format_number("%.3f", r.rotation_deg) + " | " + percent(r.eq13_translation_percent) + " | " +
          percent(r.eq13_rotation_percent) + " | " + format_number("%.1f %%", 100.0 * r.long_straight_rate) + " |\n";
  md += c.accuracy_extra_rows + "\n" + c.accuracy_note + "\n\n";
  // Once, for the first csm_linefit row (a scenario may list a variant twice).
  const auto linefit = std::find_if(c.accuracy.begin(), c.accuracy.end(),
                                    [](const AccuracyRow& r) { return r.variant == "csm_linefit"; });
  if (linefit != c.accuracy.end())
    md += paper_claim_markdown(linefit->eq13_translation_percent, linefit->eq13_rotation_percent);
  return md;
}

std::string cost_markdown(const ReportContent& c) {
  std::string md = "## Cost (the paper's Table 5)\n\n";
  md +=
      "| variant | mean time per pose | median time per pose | average matching rate | start-up |\n"
      "|---|---:|---:|---:|---:|\n";
  for (const CostRow& r : c.cost)
    md += "| " + r.variant + " | " + format_number("%.3f ms", r.mean_ms) + " | " +
          format_number("%.3f ms", r.median_ms) + " | " + format_number("%.2f %%", 100.0 * r.matching_rate) + " | " +
          format_number("%.3f s", r.startup_s) + " |\n";
  return md + c.cost_extra_rows + "\n" + c.cost_note + "\n\n";
}

std::string expect_markdown(const ReportContent& c) {
  if (c.checks.empty()) return "";
  std::string md = "## Expectations (" + std::string(c.passed ? "all held" : "FAILED") + ")\n\n";
  if (!c.margin_note.empty()) md += c.margin_note + "\n\n";
  md += "| check | value | bound | result |\n|---|---:|---:|---|\n";
  for (const Check& k : c.checks)
    md += "| " + k.what + " | " +
          (!k.ran        ? "not run"
           : !k.measured ? "not measured"
                         : format_number("%.4f", k.value)) +
          " | " + format_number("%.4f", k.bound) + " | " +
          (!k.ran     ? "skipped"
           : k.passed ? "ok"
                      : "FAILED") +
          " |\n";
  return md + "\n";
}

std::string external_failures_markdown(const std::map<std::string, std::string>& failures) {
  if (failures.empty()) return "";
  std::string md = "## External localizers that FAILED\n\nLeft out of every table above.\n\n";
  for (const auto& [name, why] : failures) md += "- " + name + ": " + why + "\n";
  return md + "\n";
}

std::string figures_markdown(const std::vector<std::string>& figures) {
  if (figures.empty()) return "";
  std::string md = "## Figures\n\n";
  for (const auto& f : figures) md += "![" + f + "](" + f + ")\n\n";
  return md;
}

}  // namespace

std::string report_markdown(const ReportContent& c) {
  return "# " + c.title + "\n\n" + c.intro + accuracy_markdown(c) + c.source_sections + cost_markdown(c) +
         expect_markdown(c) + external_failures_markdown(c.external_failures) + figures_markdown(c.figures);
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

void add_outcome_json(Json& j, const std::string& margin_note, const std::vector<Check>& checks,
                      const std::map<std::string, std::string>& external_failures, bool passed) {
  Json e = Json::object();
  e["margin"] = margin_note;
  Json list = Json::array();
  for (const Check& c : checks) {
    Json one = Json::object();
    one["what"] = c.what;
    one["value"] = c.ran && c.measured ? Json(c.value) : Json();
    one["bound"] = c.bound;
    one["ran"] = c.ran;
    if (!c.measured) one["measured"] = false;
    one["passed"] = c.passed;
    list.push_back(one);
  }
  e["checks"] = list;
  j["expect"] = e;
  if (!external_failures.empty()) {
    Json f = Json::object();
    for (const auto& [name, why] : external_failures) f[name] = why;
    j["external_failures"] = f;
  }
  j["passed"] = passed;
}

}  // namespace hallway::harness
