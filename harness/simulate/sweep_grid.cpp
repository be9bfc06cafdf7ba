#include "harness/simulate/sweep_grid.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "config/config_error.h"
#include "config/yaml_keys.h"

namespace hallway::harness {
namespace {

// A shard's figure: a finite number in [0, hi] (an RMSE is not negative, a rate at most 1).
double figure_in(const Json& j, const std::string& key, double hi) {
  if (j.is_number() && std::isfinite(j.get<double>()) && j.get<double>() >= 0.0 && j.get<double>() <= hi)
    return j.get<double>();
  throw std::runtime_error(key + " is " + j.dump() + "; expected a number in [0, " + config::number_text(hi) + "]");
}

}  // namespace

std::string digest(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : text) h = (h ^ std::uint8_t(c)) * 1099511628211ull;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<std::vector<std::string>> combinations_of(const std::vector<SweepAxis>& axes) {
  double count = 1.0;
  for (const auto& axis : axes) count *= double(axis.values.size());
  if (count > double(kMaxSweepCombinations))
    throw config::UsageError("sweep: the --set values make " + config::number_text(count) + " combinations; at most " +
                             std::to_string(kMaxSweepCombinations));
  std::vector<std::vector<std::string>> combinations{{}};
  for (const auto& axis : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : combinations)
      for (const auto& v : axis.values) {
        next.push_back(c);
        next.back().push_back(v);
      }
    combinations = next;
  }
  return combinations;
}

std::vector<std::pair<std::size_t, std::size_t>> tasks_of(const std::vector<std::size_t>& seed_count) {
  std::vector<std::pair<std::size_t, std::size_t>> tasks;
  for (std::size_t c = 0; c < seed_count.size(); ++c)
    for (std::size_t k = 0; k < seed_count[c]; ++k) tasks.emplace_back(c, k);
  return tasks;
}

Json grid_json(const Grid& g) {
  Json axes = Json::array();
  for (const auto& a : g.axes) axes.push_back(Json{{"key", a.key}, {"values", a.values}});
  return Json{{"scenario", g.scenario_name}, {"scenario_digest", g.scenario_digest}, {"axes", axes},
              {"variants", g.variants},      {"seeds_option", g.seeds_option},       {"first_seed", g.first_seed},
              {"seed_count", g.seed_count}};
}

std::uint64_t whole_in(const Json& j, const std::string& key, std::uint64_t lo, std::uint64_t hi) {
  if (j.is_number_unsigned() && j.get<std::uint64_t>() >= lo && j.get<std::uint64_t>() <= hi)
    return j.get<std::uint64_t>();
  throw std::runtime_error(key + " is " + j.dump() + "; expected a whole number in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "]");
}

Grid grid_from_json(const Json& j) {
  Grid g;
  g.scenario_name = j.at("scenario").get<std::string>();
  g.scenario_digest = j.at("scenario_digest").get<std::string>();
  for (const auto& a : j.at("axes")) g.axes.push_back({a.at("key"), a.at("values")});
  g.variants = j.at("variants").get<std::vector<std::string>>();
  g.seeds_option = int(whole_in(j.at("seeds_option"), "grid.seeds_option", 0, 1000));
  if (g.variants.empty()) throw std::runtime_error("grid.variants is empty; a sweep runs at least one variant");
  // A scenario's seed is at most 2^31 - 1, and a combination's seeds run on from it (up to 1000).
  for (const Json& s : j.at("first_seed")) g.first_seed.push_back(whole_in(s, "grid.first_seed", 0, 2147483647));
  std::size_t tasks = 0;
  for (const Json& s : j.at("seed_count")) {
    g.seed_count.push_back(std::size_t(whole_in(s, "grid.seed_count", 1, 1000)));
    tasks += g.seed_count.back();
  }
  g.combinations = combinations_of(g.axes);
  if (g.combinations.size() != g.seed_count.size() || g.first_seed.size() != g.seed_count.size())
    throw std::runtime_error("seed_count and first_seed need one entry per combination");
  if (tasks > kMaxSweepTasks)
    throw std::runtime_error("grid.seed_count makes " + std::to_string(tasks) + " tasks; at most " +
                             std::to_string(kMaxSweepTasks));
  g.tasks = tasks_of(g.seed_count);
  return g;
}

void read_shard_tasks(const Json& j, const std::string& file, const Grid& grid, int k, int n,
                      std::map<std::size_t, TaskResult>& done) {
  for (const auto& task : j.at("tasks")) {
    const std::size_t t = std::size_t(whole_in(task.at("task"), "tasks[].task", 0, kMaxSweepTasks));
    if (t >= grid.tasks.size() || t % std::size_t(n) != std::size_t(k - 1) ||
        whole_in(task.at("combination"), "tasks[].combination", 0, kMaxSweepTasks) != grid.tasks[t].first ||
        whole_in(task.at("seed_index"), "tasks[].seed_index", 0, kMaxSweepTasks) != grid.tasks[t].second ||
        done.count(t))
      throw config::UsageError(file + ": task " + std::to_string(t) + " does not belong to shard " + std::to_string(k) +
                               "/" + std::to_string(n));
    TaskResult r;
    for (const auto& v : grid.variants) {
      const Json& c = task.at("variants").at(v);
      r[v] = {figure_in(c.at("rmse_translation_m"), v + ".rmse_translation_m", 1e9),
              figure_in(c.at("rmse_rotation_deg"), v + ".rmse_rotation_deg", 1e9),
              figure_in(c.at("long_straight_rate"), v + ".long_straight_rate", 1.0)};
    }
    done[t] = r;
  }
}

}  // namespace hallway::harness
