#include "harness/sweep.h"

#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "harness/json.h"
#include "harness/metrics.h"
#include "harness/parallel.h"
#include "harness/run_loop.h"
#include "harness/scenario.h"
#include "harness/staged_dir.h"
#include "localizer/variants.h"
#include "sim/config_error.h"
#include "sim/yaml_reader.h"

namespace hallway::harness {
namespace {

struct Axis {
  std::string key;  // dotted path into the scenario YAML, e.g. localizer.fusion.p
  std::vector<std::string> values;
};

struct SweepArgs {
  std::string scenario;
  std::vector<Axis> axes;
  int seeds = 0;  // 0: the scenario's
  std::vector<std::string> variants;
  std::string out;
  int jobs = default_jobs();
};

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The value of a whole-number option, in [lo, hi].
int whole_number(const std::string& option, const std::string& v, long lo, long hi) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end || n < lo || n > hi)
    throw std::invalid_argument("sweep: " + option + " expects a whole number in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got '" + v + "'");
  return int(n);
}

SweepArgs parse_sweep_args(const std::vector<std::string>& args) {
  SweepArgs a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw std::invalid_argument("sweep: option " + s + " needs a value");
      return args[++i];
    };
    if (s == "--set") {
      const std::string v = value();
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == v.size())
        throw std::invalid_argument("sweep: --set expects KEY=V1,V2,... (e.g. localizer.fusion.p=0.1,0.3), got '" + v + "'");
      a.axes.push_back({v.substr(0, eq), split(v.substr(eq + 1), ',')});
    } else if (s == "--seeds") {
      a.seeds = whole_number(s, value(), 1, 1000);
    } else if (s == "--jobs") {
      a.jobs = whole_number(s, value(), 1, 256);
    } else if (s == "--variants") {
      a.variants = split(value(), ',');
      for (const auto& v : a.variants)
        if (!localizer::is_variant_name(v)) throw std::invalid_argument("sweep: unknown variant '" + v + "'");
    } else if (s == "--out") {
      a.out = value();
    } else if (s.rfind("--", 0) == 0 || !a.scenario.empty()) {
      throw std::invalid_argument("sweep: unexpected argument '" + s +
                                  "'; usage: hallway sweep SCENARIO.yaml --set KEY=V1,V2,... [--set ...] "
                                  "[--seeds N] [--variants a,b] [--jobs N] [--out FILE.json]");
    } else {
      a.scenario = s;
    }
  }
  if (a.scenario.empty() || a.axes.empty())
    throw std::invalid_argument("sweep: give a SCENARIO.yaml and at least one --set KEY=V1,V2,...");
  return a;
}

// Sets root[k1][k2]... = value, creating maps on the way.
void set_path(YAML::Node root, const std::string& key, const std::string& value) {
  const auto parts = split(key, '.');
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (node[parts[i]] && !node[parts[i]].IsMap())
      throw sim::ConfigError("sweep: --set " + key + ": '" + parts[i] + "' is not a map in the scenario");
    YAML::Node child = node[parts[i]];
    node.reset(child);  // yaml-cpp's operator= would overwrite the node's content instead
  }
  node[parts.back()] = YAML::Load(value);
}

}  // namespace

int run_sweep(const std::vector<std::string>& args) {
  const SweepArgs a = parse_sweep_args(args);
  const YAML::Node base = sim::load_yaml_file(a.scenario);
  // Every combination, the first axis varying slowest.
  std::vector<std::vector<std::string>> combos{{}};
  for (const auto& axis : a.axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : combos)
      for (const auto& v : axis.values) {
        next.push_back(c);
        next.back().push_back(v);
      }
    combos = next;
  }
  // Load (and so check) every combination before running any.
  std::vector<Scenario> scenarios;
  for (const auto& c : combos) {
    YAML::Node root = YAML::Clone(base);
    for (std::size_t i = 0; i < a.axes.size(); ++i) set_path(root, a.axes[i].key, c[i]);
    scenarios.push_back(scenario_from_yaml(root, a.scenario));
  }
  Json rows = Json::array();
  std::string header = "|", rule = "|";
  for (const auto& axis : a.axes) header += " " + axis.key + " |", rule += "---|";
  const std::vector<std::string> variants = a.variants.empty() ? scenarios.front().variants : a.variants;
  for (const auto& v : variants) header += " " + v + " [m / deg] |", rule += "---:|";
  std::printf("%s\n%s\n", header.c_str(), rule.c_str());
  // Every (combination, seed) is one task on --jobs threads, each with its result slot.
  struct CombinationMap {
    localizer::LikelihoodField field;
    std::unique_ptr<localizer::GlobalLocalizer> global;
  };
  std::vector<CombinationMap> maps(scenarios.size());
  run_indexed(scenarios.size(), a.jobs, [&](std::size_t c) {
    const auto grid = scenario_map(scenarios[c]);
    maps[c].field = localizer::make_likelihood_field(grid, scenarios[c].localizer.field);
    maps[c].global = make_recovery_search(grid, scenarios[c].localizer);
  });
  std::vector<std::vector<SeedMetrics>> per_seed(scenarios.size());
  for (std::size_t c = 0; c < scenarios.size(); ++c)
    per_seed[c].resize(std::size_t(a.seeds > 0 ? a.seeds : int(scenarios[c].seeds.size())));
  std::vector<std::pair<std::size_t, std::size_t>> tasks;
  for (std::size_t c = 0; c < scenarios.size(); ++c)
    for (std::size_t k = 0; k < per_seed[c].size(); ++k) tasks.emplace_back(c, k);
  run_indexed(tasks.size(), a.jobs, [&](std::size_t t) {
    const auto [c, k] = tasks[t];
    const Scenario& sc = scenarios[c];
    per_seed[c][k] = score_run(
        run_simulation(sc, sc.seeds.front() + std::uint64_t(k), variants, {maps[c].field, maps[c].global.get()}));
  });
  for (std::size_t c = 0; c < scenarios.size(); ++c) {
    const std::vector<SeedMetrics>& seeds = per_seed[c];
    const auto mean = mean_over_seeds(seeds, variants);
    Json row = Json::object();
    std::string line = "|";
    for (std::size_t i = 0; i < a.axes.size(); ++i) {
      row[a.axes[i].key] = combos[c][i];
      line += " " + combos[c][i] + " |";
    }
    for (const auto& v : variants) {
      char cell[64];
      std::snprintf(cell, sizeof cell, " %.4f / %.3f |", mean.at(v).rmse_translation_m, mean.at(v).rmse_rotation_deg);
      line += cell;
      Json m = Json::object();
      m["rmse_translation_m"] = mean.at(v).rmse_translation_m;
      m["rmse_rotation_deg"] = mean.at(v).rmse_rotation_deg;
      m["long_straight_rate"] = mean.at(v).long_straight_rate;
      row[v] = m;
    }
    rows.push_back(row);
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
  if (!a.out.empty()) {
    Json j = Json::object();
    j["scenario"] = scenarios.front().name;
    j["seeds"] = a.seeds > 0 ? a.seeds : int(scenarios.front().seeds.size());
    j["rows"] = rows;
    write_text_file(a.out, j.dump());
  }
  return 0;
}

}  // namespace hallway::harness
