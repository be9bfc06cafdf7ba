// hallway_docs: prints docs/yaml-reference.md and the three JSON Schemas from the key table.
//   hallway_docs --write DIR   writes the four files into DIR (docs/ of the source tree)
//   hallway_docs --check DIR   exit 1, naming the first differing line, when DIR's copies differ
// CTest runs --check (docs_up_to_date), so a key table change without regenerated docs fails.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "harness/formats/json.h"
#include "tools/key_docs.h"

namespace {

using Files = std::vector<std::pair<std::string, std::string>>;  // file name, content

Files generated() {
  return {{"yaml-reference.md", hallway::tools::reference_markdown()},
          {"hallway-scenario.schema.json", hallway::tools::scenario_schema().dump(2) + "\n"},
          {"hallway-world.schema.json", hallway::tools::world_schema().dump(2) + "\n"},
          {"hallway-replay-expect.schema.json", hallway::tools::replay_expect_schema().dump(2) + "\n"}};
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// 0 when equal; otherwise the 1-based number of the first line that differs.
std::size_t first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (std::size_t line = 1;; ++line) {
    const bool ga = bool(std::getline(sa, la)), gb = bool(std::getline(sb, lb));
    if (!ga && !gb) return a == b ? 0 : line;
    if (ga != gb || la != lb) return line;
  }
}

int check(const std::string& dir) {
  int status = 0;
  for (const auto& [name, content] : generated()) {
    const std::string path = dir + "/" + name;
    if (const std::size_t line = first_difference(read_file(path), content)) {
      std::cerr << path << ":" << line
                << ": differs from the key table; regenerate with `build/tools/hallway_docs --write " << dir
                << "` and commit (diff: build/tools/hallway_docs --print " << name << " | diff " << path << " -)\n";
      status = 1;
    }
  }
  if (status == 0) std::cout << "docs in " << dir << " match the key table\n";
  return status;
}

int write(const std::string& dir) {
  for (const auto& [name, content] : generated()) {
    std::ofstream out(dir + "/" + name, std::ios::binary);
    out << content;
    if (!out) {
      std::cerr << dir << "/" << name << ": cannot write\n";
      return 3;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--write") return write(args[1]);
  if (args.size() == 2 && args[0] == "--check") return check(args[1]);
  if (args.size() == 2 && args[0] == "--print") {
    for (const auto& [name, content] : generated())
      if (name == args[1]) {
        std::cout << content;
        return 0;
      }
  }
  std::cerr << "usage: hallway_docs --write DIR | --check DIR | --print FILE_NAME\n";
  return 2;
}
