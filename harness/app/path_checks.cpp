#include "harness/app/path_checks.h"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "config/config_error.h"

namespace hallway::harness {

namespace fs = std::filesystem;

std::vector<std::string> scenario_files(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const auto& p : paths) {
    if (fs::is_directory(p)) {
      std::vector<std::string> in_dir;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file() && e.path().extension() == ".yaml") in_dir.push_back(e.path().string());
      std::sort(in_dir.begin(), in_dir.end());
      if (in_dir.empty()) throw config::UsageError(p + ": no *.yaml scenario in this folder");
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::exists(p)) {
      files.push_back(p);
    } else {
      throw config::UsageError(p + ": no such scenario file or folder");
    }
  }
  if (files.empty())
    throw config::UsageError("run: give at least one SCENARIO.yaml or folder (see hallway run --help)");
  return files;
}

namespace {

struct Named {
  std::string what;  // "--junit", "the scenario", ...
  fs::path path;     // resolved
};

fs::path resolved(const std::string& p) {
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

// Whether inner is outer or lies below it, component by component.
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}

[[noreturn]] void clash(const std::string& what) { throw config::UsageError(what + "; choose another path"); }

struct Paths {
  std::vector<Named> inputs, outputs, results;  // results: folders the command replaces whole
};

// Where a command reads, writes, and which results folders it replaces.
Paths paths_of(const std::string& cmd, const CommandTexts& a) {
  Paths p;
  auto input = [&](const std::string& what, const std::string& path) {
    if (!path.empty()) p.inputs.push_back({what, resolved(path)});
  };
  auto output = [&](const std::string& what, const std::string& path) {
    if (!path.empty()) p.outputs.push_back({what, resolved(path)});
  };
  const fs::path out_root = a.out.empty() ? fs::path("results") : fs::path(a.out);
  if (cmd == "run") {
    for (const std::string& f : scenario_files(a.positional)) {
      const std::string name = fs::path(f).stem().string();
      if (name == "." || name == ".." || name.empty())
        throw config::UsageError(f + ": a scenario's name is its file's stem, and '" + name +
                                 "' names no folder of its own; rename the file");
      input("the scenario", f);
      p.results.push_back({"the results folder of " + f, resolved((out_root / name).string())});
    }
  } else if (cmd == "replay") {
    for (const std::string& d : a.positional) {
      input("the dataset", d);
      const fs::path n = fs::path(d).lexically_normal();  // "aces/" names its folder too
      const fs::path name = n.filename().empty() ? n.parent_path().filename() : n.filename();
      p.results.push_back({"the results folder of " + d, resolved((out_root / name).string())});
    }
    input("--bag", a.bag);
    input("--map", a.map);
    if (!a.map.empty() && !a.bag.empty())  // a replay without a reference is named after its bag
      p.results.push_back({"the results folder of " + a.bag, resolved((out_root / fs::path(a.bag).stem()).string())});
  } else if (cmd == "twin") {
    for (const std::string& d : a.positional) input("the dataset", d);
    if (!a.out.empty()) p.results.push_back({"the twin folder (--out)", resolved(a.out)});
  } else if (cmd != "figures") {
    for (const std::string& f : a.positional) input("the input", f);
    output("--out", a.out);
  }
  input("--expect", a.expect);
  input("--world", cmd == "figures" ? "" : a.world);
  input("--twin", a.twin);
  input("--scenario", a.scenario);
  output("--junit", a.junit);
  output("--figure", a.figure);
  output("--per-query", a.per_query);
  return p;
}

}  // namespace

void check_output_paths(const std::string& cmd, const CommandTexts& a) {
  const Paths p = paths_of(cmd, a);
  std::error_code ec;
  for (std::size_t k = 0; k < p.outputs.size(); ++k)
    for (std::size_t l = k + 1; l < p.outputs.size(); ++l)
      if (p.outputs[k].path == p.outputs[l].path)
        clash(p.outputs[k].what + " and " + p.outputs[l].what + " are both " + p.outputs[k].path.string());
  for (const Named& o : p.outputs)
    for (const Named& i : p.inputs) {
      if (o.path == i.path) clash(o.what + " " + o.path.string() + " is also " + i.what);
      if (fs::is_directory(i.path, ec) && within(o.path, i.path) && fs::exists(o.path, ec))
        clash(o.what + " " + o.path.string() + " would overwrite a file of " + i.what + " " + i.path.string());
    }
  for (const Named& r : p.results) {
    for (const Named& o : p.outputs)
      if (within(o.path, r.path))
        clash(o.what + " " + o.path.string() + " lies inside " + r.what + ", " + r.path.string() +
              ", which this command replaces");
    for (const Named& i : p.inputs)
      if (within(i.path, r.path))
        clash(i.what + " " + i.path.string() + " lies inside " + r.what + ", " + r.path.string() +
              ", which this command replaces");
  }
}

}  // namespace hallway::harness
