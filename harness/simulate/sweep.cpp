#include "harness/simulate/sweep.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>

#include "config/config_error.h"
#include "config/input_file.h"
#include "config/option_values.h"
#include "config/yaml_reader.h"
#include "harness/eval/metrics.h"
#include "harness/formats/json.h"
#include "harness/formats/staged_dir.h"
#include "harness/run/parallel.h"
#include "harness/run/run_loop.h"
#include "harness/simulate/scenario.h"
#include "harness/simulate/simulation_run.h"
#include "harness/simulate/sweep_figure.h"
#include "harness/simulate/sweep_grid.h"
#include "localizer/variants.h"

namespace hallway::harness {
namespace {

// Sets root[k1][k2]... = value, creating maps on the way.
void set_path(YAML::Node root, const std::string& key, const std::string& value) {
  const auto parts = config::split_list(key, '.');
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (node[parts[i]] && !node[parts[i]].IsMap())
      throw config::ConfigError("sweep: --set " + key + ": '" + parts[i] + "' is not a map in the scenario");
    YAML::Node child = node[parts[i]];
    node.reset(child);  // yaml-cpp's operator= would overwrite the node's content instead
  }
  try {
    node[parts.back()] = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw config::UsageError("option --set " + key + ": '" + value + "' is not a YAML value (" + e.msg + ")");
  }
}

// Loads (and so checks) every combination's scenario before any runs.
std::vector<Scenario> load_grid(const SweepOptions& o, Grid& g) {
  const Scenario base = scenario_from_yaml(config::load_yaml_file(o.scenario), o.scenario);  // checked first
  std::ifstream in(o.scenario, std::ios::binary);
  g.scenario_digest = digest(std::string(std::istreambuf_iterator<char>(in), {}));
  g.axes = o.axes;
  g.seeds_option = o.seeds;
  g.combinations = combinations_of(o.axes);
  // Refused before 10,000 scenarios are loaded (27 s) when the base scenario's seeds already make
  // too many runs; a --set of `seeds` is checked again below.
  const double base_runs = double(g.combinations.size()) * double(o.seeds > 0 ? o.seeds : int(base.seeds.size()));
  if (base_runs > double(kMaxSweepTasks))
    throw config::UsageError("sweep: " + std::to_string(g.combinations.size()) + " combinations x their seeds make " +
                             config::number_text(base_runs) + " runs; at most " + std::to_string(kMaxSweepTasks));
  std::vector<Scenario> scenarios;
  WorldMemo worlds;  // every combination reads the same world file, unless an axis sets `world`
  for (const auto& c : g.combinations) {
    // Loaded afresh, not YAML::Clone'd: a clone drops the marks, so messages would say line 1.
    YAML::Node root = config::load_yaml_file(o.scenario);
    for (std::size_t i = 0; i < o.axes.size(); ++i) set_path(root, o.axes[i].key, c[i]);
    scenarios.push_back(scenario_from_yaml(root, o.scenario, std::ref(worlds)));
    g.first_seed.push_back(scenarios.back().seeds.front());
    g.seed_count.push_back(std::size_t(o.seeds > 0 ? o.seeds : int(scenarios.back().seeds.size())));
  }
  g.scenario_name = scenarios.front().name;
  g.variants = o.variants.empty() ? scenarios.front().variants : o.variants;
  if (const std::size_t tasks = std::accumulate(g.seed_count.begin(), g.seed_count.end(), std::size_t(0));
      tasks > kMaxSweepTasks)
    throw config::UsageError("sweep: " + std::to_string(g.combinations.size()) + " combinations x their seeds make " +
                             std::to_string(tasks) + " runs; at most " + std::to_string(kMaxSweepTasks));
  g.tasks = tasks_of(g.seed_count);
  return scenarios;
}

// Runs the tasks of `selected` (indices into g.tasks), each on its own slot, --jobs at a time.
std::map<std::size_t, TaskResult> run_tasks(const std::vector<Scenario>& scenarios, const Grid& g,
                                            const std::vector<std::size_t>& selected, int jobs) {
  struct CombinationMap {
    localizer::LikelihoodField field;
    std::unique_ptr<localizer::GlobalLocalizer> global;
  };
  std::set<std::size_t> used;
  for (const std::size_t t : selected) used.insert(g.tasks[t].first);
  const std::vector<std::size_t> combos(used.begin(), used.end());
  std::vector<CombinationMap> maps(scenarios.size());
  run_indexed(combos.size(), jobs, [&](std::size_t i) {
    const Scenario& sc = scenarios[combos[i]];
    const auto grid = scenario_map(sc);
    maps[combos[i]].field = localizer::make_likelihood_field(grid, sc.localizer.field);
    maps[combos[i]].global = make_recovery_search(grid, sc.localizer);
  });
  std::vector<TaskResult> slots(selected.size());
  run_indexed(selected.size(), jobs, [&](std::size_t i) {
    const auto [c, k] = g.tasks[selected[i]];
    const Scenario& sc = scenarios[c];
    const SeedMetrics m = score_run(
        run_simulation(sc, g.first_seed[c] + std::uint64_t(k), g.variants, {maps[c].field, maps[c].global.get()}));
    for (const auto& v : g.variants) {
      const VariantMetrics& vm = m.variants.at(v);
      slots[i][v] = {vm.rmse_translation_m, vm.rmse_rotation_deg, vm.long_straight_rate};
    }
  });
  std::map<std::size_t, TaskResult> out;
  for (std::size_t i = 0; i < selected.size(); ++i) out[selected[i]] = slots[i];
  return out;
}

// Means over seeds per combination, through mean_over_seeds (so a sweep's figures are the run's).
std::vector<std::map<std::string, VariantMetrics>> combination_means(const Grid& g,
                                                                     const std::map<std::size_t, TaskResult>& done) {
  std::vector<std::vector<SeedMetrics>> per_seed(g.combinations.size());
  for (const auto& [t, result] : done) {
    SeedMetrics s;
    for (const auto& [v, cell] : result) {
      VariantMetrics& vm = s.variants[v];
      vm.rmse_translation_m = cell.rmse_translation_m;
      vm.rmse_rotation_deg = cell.rmse_rotation_deg;
      vm.long_straight_rate = cell.long_straight_rate;
    }
    per_seed[g.tasks[t].first].push_back(s);
  }
  std::vector<std::map<std::string, VariantMetrics>> means;
  for (const auto& seeds : per_seed) means.push_back(mean_over_seeds(seeds, g.variants));
  return means;
}

// The table on stdout, the JSON (--out) and the figure (--figure) of a whole sweep.
void report(const Grid& g, const std::map<std::size_t, TaskResult>& done, const std::string& out,
            const std::string& figure) {
  const auto means = combination_means(g, done);
  std::string header = "|", rule = "|";
  for (const auto& axis : g.axes) header += " " + axis.key + " |", rule += "---|";
  for (const auto& v : g.variants) header += " " + v + " [m / deg] |", rule += "---:|";
  std::printf("%s\n%s\n", header.c_str(), rule.c_str());
  Json rows = Json::array();
  for (std::size_t c = 0; c < g.combinations.size(); ++c) {
    Json row = Json::object();
    std::string line = "|";
    for (std::size_t i = 0; i < g.axes.size(); ++i) {
      row[g.axes[i].key] = g.combinations[c][i];
      line += " " + g.combinations[c][i] + " |";
    }
    for (const auto& v : g.variants) {
      const VariantMetrics& m = means[c].at(v);
      char cell[64];
      std::snprintf(cell, sizeof cell, " %.4f / %.3f |", m.rmse_translation_m, m.rmse_rotation_deg);
      line += cell;
      row[v] = Json{{"rmse_translation_m", m.rmse_translation_m},
                    {"rmse_rotation_deg", m.rmse_rotation_deg},
                    {"long_straight_rate", m.long_straight_rate}};
    }
    rows.push_back(row);
    std::printf("%s\n", line.c_str());
  }
  std::fflush(stdout);
  if (!out.empty()) {
    Json j = Json::object();
    j["scenario"] = g.scenario_name;
    j["seeds"] = g.seeds_option > 0 ? std::size_t(g.seeds_option) : g.seed_count.front();
    j["rows"] = rows;
    write_text_file(out, dump_json(j));
  }
  if (!figure.empty()) draw_sweep_figure(g.scenario_name, g.axes, g.variants, g.combinations, means, figure);
}

}  // namespace

namespace {

// The values of --set KEY=V1,V2,...: split at the commas outside brackets, so a list value sweeps
// as one (start=[2,2,0],[3,2,0]); an empty value (0.3,,0.4) is an error, not dropped.
std::vector<std::string> sweep_values(const std::string& key, const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  for (const char c : text) {
    depth += (c == '[' || c == '{') - (c == ']' || c == '}');
    if (c == ',' && depth == 0)
      out.emplace_back();
    else
      out.back() += c;
  }
  for (const std::string& v : out)
    if (v.find_first_not_of(" \t") == std::string::npos)
      throw config::UsageError("option --set " + key + ": an empty value in '" + text + "'");
  return out;
}

}  // namespace

SweepAxis parse_sweep_axis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw config::UsageError("option --set: expected KEY=V1,V2,... (e.g. localizer.fusion.p=0.1,0.3), got '" + text +
                             "'");
  SweepAxis axis{text.substr(0, eq), sweep_values(text.substr(0, eq), text.substr(eq + 1))};
  // A dotted path of names: '.', '..', 'a..b' or a trailing dot name no key (and split to nothing).
  const std::string& k = axis.key;
  const bool named =
      k.front() != '.' && k.back() != '.' && k.find("..") == std::string::npos &&
      k.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.") == std::string::npos;
  if (!named)
    throw config::UsageError("option --set: '" + axis.key +
                             "' is not a dotted key of names (letters, digits, '_'; e.g. localizer.fusion.p)");
  if (axis.values.empty()) throw config::UsageError("option --set " + axis.key + ": expected at least one value");
  return axis;
}

void parse_shard(const std::string& text, int& shard, int& shards) {
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    throw config::UsageError("option --shard: expected K/N (e.g. 2/4), got '" + text + "'");
  shards = int(config::parse_whole_number("--shard", text.substr(slash + 1), 1, 10000));
  shard = int(config::parse_whole_number("--shard", text.substr(0, slash), 1, shards));
}

int run_sweep(const SweepOptions& options) {
  if (options.scenario.empty() || options.axes.empty())
    throw config::UsageError(
        "sweep: give a SCENARIO.yaml and at least one --set KEY=V1,V2,... (see hallway sweep --help)");
  for (std::size_t i = 0; i < options.axes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (options.axes[i].key == options.axes[j].key)
        throw config::UsageError("sweep: --set " + options.axes[i].key + " is given twice (one --set per key)");
  const bool sharded = options.sharded;
  if (sharded && options.out.empty())
    throw config::UsageError("sweep: --shard needs --out FILE.json (the part merge reads)");
  if (sharded && !options.figure.empty())
    throw config::UsageError(
        "sweep: --figure is drawn by the whole sweep; give it to hallway merge instead of --shard");
  Grid g;
  const std::vector<Scenario> scenarios = load_grid(options, g);
  std::vector<std::size_t> selected;
  for (std::size_t t = 0; t < g.tasks.size(); ++t)
    if (t % std::size_t(options.shards) == std::size_t(options.shard - 1)) selected.push_back(t);
  const auto done = run_tasks(scenarios, g, selected, options.jobs);
  if (!sharded) {
    report(g, done, options.out, options.figure);
    return 0;
  }
  // A shard keeps every figure exactly (17 significant digits), so the merge's means are the
  // unsharded sweep's to the last bit.
  Json tasks = Json::array();
  for (const auto& [t, result] : done) {
    Json variants = Json::object();
    for (const auto& [v, cell] : result)
      variants[v] = Json{{"rmse_translation_m", cell.rmse_translation_m},
                         {"rmse_rotation_deg", cell.rmse_rotation_deg},
                         {"long_straight_rate", cell.long_straight_rate}};
    tasks.push_back(Json{
        {"task", t}, {"combination", g.tasks[t].first}, {"seed_index", g.tasks[t].second}, {"variants", variants}});
  }
  Json j = Json::object();
  j["sweep_shard"] = Json{{"shard", options.shard}, {"shards", options.shards}};
  j["grid"] = grid_json(g);
  j["tasks"] = tasks;
  write_text_file(options.out, j.dump(2) + "\n");
  std::printf("%s shard %d/%d: %zu of %zu tasks -> %s\n", g.scenario_name.c_str(), options.shard, options.shards,
              selected.size(), g.tasks.size(), options.out.c_str());
  std::fflush(stdout);
  return 0;
}

int run_merge(const std::vector<std::string>& shard_files, const std::string& out, const std::string& figure) {
  if (shard_files.empty())
    throw config::UsageError("merge: give the SHARD.json files of one sweep (see hallway merge --help)");
  std::optional<Grid> grid;
  Json first_grid;
  int shards = 0;
  std::map<int, std::string> seen;  // shard number -> file
  std::map<std::size_t, TaskResult> done;
  for (const auto& file : shard_files) {
    Json j;
    try {
      std::string problem;
      const std::string text = config::read_input_file(file, config::kMaxInputFileBytes, "a shard file", problem);
      if (!problem.empty()) throw config::UsageError(problem);
      j = Json::parse(text);
      if (!j.is_object() || !j.contains("sweep_shard"))
        throw config::UsageError(
            file + ": not a sweep shard (no sweep_shard key; write shards with hallway sweep --shard K/N)");
      const int n = int(whole_in(j.at("sweep_shard").at("shards"), "sweep_shard.shards", 1, 10000));
      const int k = int(whole_in(j.at("sweep_shard").at("shard"), "sweep_shard.shard", 1, std::uint64_t(n)));
      if (!grid) {
        grid = grid_from_json(j.at("grid"));
        first_grid = j.at("grid");
        shards = n;
      } else if (j.at("grid") != first_grid || n != shards) {
        throw config::UsageError(
            file +
            ": mismatched shard: its sweep (scenario, --set values, seeds, variants or shard count)"
            " differs from " +
            shard_files.front() + "'s");
      }
      if (k < 1 || k > n)
        throw config::UsageError(file + ": shard number " + std::to_string(k) + " outside 1.." + std::to_string(n));
      if (seen.count(k))
        throw config::UsageError(file + ": duplicated shard " + std::to_string(k) + "/" + std::to_string(n) +
                                 " (also " + seen[k] + ")");
      seen[k] = file;
      read_shard_tasks(j, file, *grid, k, n, done);
    } catch (const Json::exception& e) {
      throw config::UsageError(file + ": not a readable sweep shard: " + e.what());
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const config::UsageError*>(&e)) throw;
      throw config::UsageError(file + ": not a readable sweep shard: " + e.what());
    }
  }
  for (int k = 1; k <= shards; ++k)
    if (!seen.count(k))
      throw config::UsageError("merge: shard " + std::to_string(k) + "/" + std::to_string(shards) + " is missing");
  for (std::size_t t = 0; t < grid->tasks.size(); ++t)
    if (!done.count(t))
      throw config::UsageError(seen[int(t % std::size_t(shards)) + 1] + ": task " + std::to_string(t) + " is missing");
  report(*grid, done, out, figure);
  return 0;
}

}  // namespace hallway::harness
