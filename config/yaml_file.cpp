// Loading a world's or a scenario's YAML (config/yaml_reader.h): the file checked and bounded
// before it is read, a second document, too many nodes and duplicate keys refused by line, and
// yaml-cpp's own errors turned into ConfigErrors naming the file and line.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "config/input_file.h"
#include "config/yaml_reader.h"

namespace hallway::config {
namespace {

// A key given twice in one map: yaml-cpp keeps both and a lookup finds the first, so the second
// would be dropped without a word. Each list or map is walked once: an alias is the node it names
// (the same mark), and ten levels of ten aliases each ("billion laughs") would otherwise be walked
// 10^10 times.
void refuse_duplicate_keys(const YAML::Node& n, const std::string& path, std::set<int>& walked) {
  if (!n.IsSequence() && !n.IsMap()) return;
  if (n.Mark().pos >= 0 && !walked.insert(n.Mark().pos).second) return;
  if (n.IsSequence())
    for (const YAML::Node& item : n) refuse_duplicate_keys(item, path, walked);
  if (!n.IsMap()) return;
  std::map<std::string, int> first_line;
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (it->first.IsScalar()) {
      const int line = it->first.Mark().line + 1;
      const auto [at, fresh] = first_line.emplace(it->first.Scalar(), line);
      if (!fresh)
        throw ConfigError(path + ":" + std::to_string(line) + ": key '" + it->first.Scalar() +
                          "' is given twice in this map (first at line " + std::to_string(at->second) + ")");
    }
    refuse_duplicate_keys(it->second, path, walked);
  }
}

// A YAML document's nodes, counted from the parser's events before any tree is built (an alias as
// the nodes it stands for): yaml-cpp holds some hundreds of bytes per node, so a 16 MB list of
// small numbers would take gigabytes (3.9 GB measured) before any key could be checked. The count
// stops the parse at the limit.
struct TooManyNodes {
  int line = 0;
};

struct DocumentEvents : YAML::EventHandler {
  int documents = 0, second_line = 0;
  std::size_t nodes = 0;
  // An alias stands for its anchor's whole subtree (the loaders read it as a copy), so it counts
  // that many nodes: one anchored wall referenced 60 times took 5 GB, counted as 61 nodes.
  std::map<YAML::anchor_t, std::size_t> anchor_nodes;
  std::vector<std::pair<YAML::anchor_t, std::size_t>> open;  // containers: anchor, nodes before

  void add(const YAML::Mark& mark, std::size_t count) {
    if (documents != 1) return;
    nodes += count;
    if (nodes > kMaxYamlNodes) throw TooManyNodes{mark.line + 1};
  }
  void node(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    if (anchor != YAML::NullAnchor) anchor_nodes[anchor] = 1;
  }
  void start(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    open.emplace_back(anchor, nodes - 1);
  }
  void end() {
    if (open.empty()) return;
    const auto [anchor, before] = open.back();
    open.pop_back();
    if (anchor != YAML::NullAnchor) anchor_nodes[anchor] = nodes - before;
  }
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second_line = std::max(mark.line + 1, 1);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { node(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = anchor_nodes.find(anchor);
    add(mark, it == anchor_nodes.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override {
    node(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    start(mark, anchor);
  }
  void OnSequenceEnd() override { end(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    start(mark, anchor);
  }
  void OnMapEnd() override { end(); }
};

// Refuses a second YAML document and a document of more than kMaxYamlNodes nodes, naming the
// line. Two documents are parsed at most: YAML::LoadAll never returned on an input a fuzzer found
// (yaml-cpp 0.7 kept yielding documents), so the documents are not all loaded.
void check_documents(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentEvents events;
  try {
    if (!parser.HandleNextDocument(events) || !parser.HandleNextDocument(events)) return;
  } catch (const TooManyNodes& e) {
    throw ConfigError(path + ":" + std::to_string(e.line) + ": more than " + std::to_string(kMaxYamlNodes) +
                      " YAML nodes; a world or scenario file may hold at most that many");
  }
  throw ConfigError(path + ":" + std::to_string(std::max(events.second_line, 1)) +
                    ": a second YAML document ('---'); a world or scenario file holds one");
}

}  // namespace

YAML::Node load_yaml_file(const std::string& path) {
  std::string problem;
  const std::string text = read_input_file(path, kMaxYamlFileBytes, "a YAML file", problem);
  if (!problem.empty()) throw ConfigError(problem);
  return load_yaml_text(text, path);
}

YAML::Node load_yaml_text(const std::string& text, const std::string& path) {
  if (text.size() > kMaxYamlFileBytes)
    throw ConfigError(path + ": " + std::to_string(text.size()) + " bytes; a YAML file may have at most " +
                      std::to_string(kMaxYamlFileBytes));
  try {
    check_documents(text, path);
    const YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw ConfigError(path + ":1: expected a map of keys at the top level");
    std::set<int> walked;
    refuse_duplicate_keys(root, path, walked);
    return root;
  } catch (const YAML::DeepRecursion& e) {  // its own message is yaml-cpp's "bad file"
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) +
                      ": lists or maps nested too deep (yaml-cpp stops at 2000 parser levels, about 1000 nested "
                      "lists); a world or scenario needs fewer than 10");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {  // e.g. the stream failing mid-read
    throw ConfigError(path + ": cannot read as YAML: " + e.what());
  }
}

}  // namespace hallway::config
