#include "harness/bench/twin_bench.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>

#include "config/config_error.h"
#include "harness/figures/figures.h"
#include "harness/formats/staged_dir.h"
#include "harness/replay/replay.h"
#include "harness/run/stopwatch.h"
#include "harness/simulate/scenario.h"
#include "harness/twin/twin_dataset.h"
#include "harness/twin/twin_writer.h"

namespace hallway::harness {
namespace {

namespace fs = std::filesystem;

// A condition: its faults on the real log's clock, given the log's duration (s from its first scan).
struct Condition {
  std::string name;
  std::function<void(LogFaults&, double duration_s)> set;
};

const std::vector<Condition>& conditions() {
  static const std::vector<Condition> c = {
      {"clean", [](LogFaults&, double) {}},
      {"every_4", [](LogFaults& f, double) { f.every = 4; }},
      {"beam_dropout_0.5", [](LogFaults& f, double) { f.beam_dropout = 0.5; }},
      {"range_max_8", [](LogFaults& f, double) { f.range_max_m = 8.0; }},
      {"odometry_bias_0.05", [](LogFaults& f, double) { f.odometry_bias = 0.05; }},
      {"start_offset",
       [](LogFaults& f, double) {
         f.start_offset = {0.3, -0.3, localizer::deg_to_rad(5.0)};
       }},
      {"odometry_reverse",
       [](LogFaults& f, double d) {
         f.odometry_reverse = {0.25 * d, 0.25 * d + 30.0};
       }},
      {"odometry_freeze",
       [](LogFaults& f, double d) {
         f.odometry_freeze = {0.4 * d, 0.4 * d + 10.0};
       }},
      {"odometry_jump",
       [](LogFaults& f, double d) {
         f.odometry_jump = {true, 0.3 * d, {0.5, 0.0, localizer::deg_to_rad(10.0)}};
       }},
  };
  return c;
}

// The faults of a condition moved to a log whose clock starts `shift` seconds later.
LogFaults shifted(LogFaults f, double shift) {
  const auto move = [shift](LogFaults::Window& w) {
    if (w.on()) w = {w.t0_s - shift, w.t1_s - shift};
  };
  move(f.odometry_reverse);
  move(f.odometry_freeze);
  if (f.odometry_jump.on) f.odometry_jump.t_s -= shift;
  return f;
}

// Scratch space for the simulated logs and the replays' folders: a StagedDir never committed, so
// it goes at the end, on an error, and on SIGINT or SIGTERM like any staging folder.
fs::path scratch_target() { return fs::temp_directory_path() / ("hallway-twin-" + std::to_string(::getpid())); }

// APE (translation RMSE) per variant of one replay.
std::map<std::string, double> replay_ape(const fs::path& folder, const TwinBenchConfig& config, const LogFaults& faults,
                                         const fs::path& out) {
  ReplayOptions o;
  o.out = out;
  o.variants = config.variants;
  o.figures = false;
  o.faults = faults;
  o.jobs = config.jobs;
  const ReplayResult r = run_replay(folder.string(), o);
  std::map<std::string, double> ape;
  for (const auto& [name, m] : r.score.variants) ape[name] = m.ape.rmse_translation_m;
  return ape;
}

double log_duration(const Dataset& d) {
  double lo = d.log.scans.front().ipc_stamp_s, hi = lo;
  for (const auto& s : d.log.scans) hi = std::max(hi, s.ipc_stamp_s);
  return hi - lo;
}

void summarize(TwinBenchResult& r) {
  std::vector<double> real, sim;
  std::size_t within = 0;
  for (TwinCell& c : r.cells) {
    double sum = 0.0, sum2 = 0.0;
    for (const double v : c.sim_m) sum += v, sum2 += v * v;
    const double n = double(c.sim_m.size());
    c.sim_mean_m = n ? sum / n : 0.0;
    c.sim_spread_m = n > 1 ? std::sqrt(std::max(0.0, (sum2 - n * c.sim_mean_m * c.sim_mean_m) / (n - 1))) : 0.0;
    c.ratio = c.real_m > 0.0 ? c.sim_mean_m / c.real_m : 0.0;
    if (c.ratio >= 0.5 && c.ratio <= 2.0) ++within;
    real.push_back(c.real_m);
    sim.push_back(c.sim_mean_m);
  }
  r.kendall_tau = kendall_tau_b(real, sim);
  r.within_factor_2 = r.cells.empty() ? 0.0 : double(within) / double(r.cells.size());
}

// Real against simulated APE per cell, log-log: each variant's cells as dots (points between NaNs
// have no neighbour to join, so the plot draws them as dots), the diagonal and the factor-2 lines.
void draw_twin_figure(const TwinBenchResult& r, std::vector<std::string> variants, const fs::path& png) {
  if (variants.empty())
    for (const TwinCell& c : r.cells)
      if (std::find(variants.begin(), variants.end(), c.variant) == variants.end()) variants.push_back(c.variant);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  LinePlot plot{r.dataset + ": the twin's APE against the log's, per variant and condition (log-log)",
                "log10 of the log's APE [m]",
                "log10 of the twin's mean APE [m]",
                {}};
  double lo = 1e9, hi = -1e9;
  for (const std::string& v : variants) {
    LinePlot::Series s{v, {}, {}};
    for (const TwinCell& c : r.cells)
      if (c.variant == v && c.real_m > 0.0 && c.sim_mean_m > 0.0) {
        s.x.insert(s.x.end(), {std::log10(c.real_m), nan});
        s.y.insert(s.y.end(), {std::log10(c.sim_mean_m), nan});
        lo = std::min({lo, s.x[s.x.size() - 2], s.y[s.y.size() - 2]});
        hi = std::max({hi, s.x[s.x.size() - 2], s.y[s.y.size() - 2]});
      }
    plot.series.push_back(s);
  }
  if (lo > hi) lo = -2.0, hi = 0.0;
  const double f2 = std::log10(2.0);
  plot.series.push_back({"twin = log", {lo, hi}, {lo, hi}});
  plot.series.push_back({"factor 2", {lo, hi, nan, lo, hi}, {lo + f2, hi + f2, nan, lo - f2, hi - f2}});
  write_line_plots_png({plot}, png.string());
}

}  // namespace

const std::vector<std::string>& twin_conditions() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& c : conditions()) n.push_back(c.name);
    return n;
  }();
  return names;
}

double kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b) {
  double concordant = 0.0, discordant = 0.0, ties_a = 0.0, ties_b = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      const double da = a[i] - a[j], db = b[i] - b[j];
      if (da == 0.0 && db == 0.0) continue;
      if (da == 0.0) {
        ties_a += 1.0;
      } else if (db == 0.0) {
        ties_b += 1.0;
      } else if ((da > 0.0) == (db > 0.0)) {
        concordant += 1.0;
      } else {
        discordant += 1.0;
      }
    }
  const double denom = std::sqrt((concordant + discordant + ties_a) * (concordant + discordant + ties_b));
  return denom > 0.0 ? (concordant - discordant) / denom : 0.0;
}

TwinBenchResult run_twin_bench(const std::string& dataset_folder, const TwinBenchConfig& config) {
  const auto t_start = Clock::now();
  const Dataset real = load_dataset(dataset_folder);
  TwinBenchResult r;
  r.dataset = real.name;
  r.fit = fit_twin(real);
  std::fputs(twin_summary(r.fit).c_str(), stderr);
  StagedDir scratch(scratch_target());
  fs::create_directories(scratch.path() / "twin");
  write_twin_files(scratch.path() / "twin", r.fit, config.seeds);
  const Scenario twin = load_scenario((scratch.path() / "twin" / kTwinScenarioFile).string());
  const double duration = log_duration(real);
  const double shift = r.fit.t0_stamp_s - real.log.scans.front().ipc_stamp_s;
  std::vector<const Condition*> chosen;
  for (const auto& c : conditions())
    if (config.conditions.empty() ||
        std::find(config.conditions.begin(), config.conditions.end(), c.name) != config.conditions.end())
      chosen.push_back(&c);
  for (const Condition* c : chosen) {
    LogFaults f;
    c->set(f, duration);
    std::cerr << "twin bench: " << real.name << " " << c->name << " (the log)\n";
    for (const auto& [variant, ape] : replay_ape(dataset_folder, config, f, scratch.path() / "real"))
      r.cells.push_back({variant, c->name, ape, {}, 0.0, 0.0, 0.0});
  }
  for (int s = 0; s < config.seeds; ++s) {
    const auto t_seed = Clock::now();
    const fs::path folder = scratch.path() / ("seed" + std::to_string(s + 1)) / real.name;
    const TwinDatasetInfo info = write_twin_dataset(twin, real, r.fit.t0_stamp_s, twin.seeds[std::size_t(s)], folder);
    r.sim_wall_s.push_back(info.sim_wall_s);
    std::cerr << "twin bench: seed " << s + 1 << ": " << info.scans << " scans, " << info.keyframes
              << " keyframes simulated in " << info.sim_wall_s << " s\n";
    std::size_t cell = 0;
    for (const Condition* c : chosen) {
      LogFaults f;
      c->set(f, duration);
      const auto ape = replay_ape(folder, config, shifted(f, shift), scratch.path() / "sim");
      for (; cell < r.cells.size() && r.cells[cell].condition == c->name; ++cell)
        r.cells[cell].sim_m.push_back(ape.at(r.cells[cell].variant));
    }
    r.seed_wall_s.push_back(ms_since(t_seed) / 1000.0);
  }
  summarize(r);
  if (!config.figure.empty()) draw_twin_figure(r, config.variants, config.figure);
  r.wall_s = ms_since(t_start) / 1000.0;
  return r;
}

std::string twin_bench_table(const TwinBenchResult& r) {
  std::string t = twin_summary(r.fit);
  char line[300];
  std::snprintf(line, sizeof line, "\n%-20s %-12s %10s %12s %10s %7s\n", "condition", "variant", "real APE",
                "twin mean", "twin σ", "ratio");
  t += line;
  for (const TwinCell& c : r.cells) {
    std::snprintf(line, sizeof line, "%-20s %-12s %9.4f m %10.4f m %8.4f m %7.2f\n", c.condition.c_str(),
                  c.variant.c_str(), c.real_m, c.sim_mean_m, c.sim_spread_m, c.ratio);
    t += line;
  }
  std::snprintf(line, sizeof line, "\n%s: Kendall tau %.3f over %zu cells; %.1f %% within a factor 2; %.0f s\n",
                r.dataset.c_str(), r.kendall_tau, r.cells.size(), 100.0 * r.within_factor_2, r.wall_s);
  t += line;
  return t;
}

Json twin_bench_json(const TwinBenchResult& r) {
  Json j;
  j["dataset"] = r.dataset;
  j["twin"] = twin_json(r.fit);
  j["seeds"] = r.sim_wall_s.size();
  Json cells = Json::array();
  for (const TwinCell& c : r.cells)
    cells.push_back({{"condition", c.condition},
                     {"variant", c.variant},
                     {"real_ape_m", c.real_m},
                     {"sim_ape_m", c.sim_m},
                     {"sim_mean_m", c.sim_mean_m},
                     {"sim_spread_m", c.sim_spread_m},
                     {"ratio", c.ratio}});
  j["cells"] = cells;
  j["kendall_tau"] = r.kendall_tau;
  j["within_factor_2"] = r.within_factor_2;
  j["sim_wall_s"] = r.sim_wall_s;
  j["seed_wall_s"] = r.seed_wall_s;
  j["wall_s"] = r.wall_s;
  return j;
}

std::string draw_twin_figure_from_json(const fs::path& json, const fs::path& dir) {
  TwinBenchResult r;
  try {
    std::error_code ec;
    if (!fs::is_regular_file(json, ec) || fs::file_size(json, ec) > (64u << 20))
      throw config::ConfigError(json.string() + ": not a regular file of at most 64 MiB");
    std::ifstream in(json, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const Json j = Json::parse(text);
    r.dataset = j.at("dataset").get<std::string>();
    for (const Json& c : j.at("cells"))
      r.cells.push_back({c.at("variant").get<std::string>(),
                         c.at("condition").get<std::string>(),
                         c.at("real_ape_m").get<double>(),
                         {},
                         c.at("sim_mean_m").get<double>(),
                         0.0,
                         0.0});
  } catch (const Json::exception& e) {
    throw config::ConfigError(json.string() + ": not the JSON of hallway bench twin (" + e.what() + ")");
  }
  const fs::path png = dir / "twin.png";
  draw_twin_figure(r, {}, png);
  return png.string();
}

}  // namespace hallway::harness
