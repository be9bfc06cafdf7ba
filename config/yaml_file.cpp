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

// A YAML document's nodes, counted from the parser's events before any tree is built: yaml-cpp
// holds some hundreds of bytes per node, so a 16 MB list of small numbers would take gigabytes
// (3.9 GB measured) before any key could be checked. The count stops the parse at the limit.
struct TooManyNodes {
  int line = 0;
};

struct DocumentEvents : YAML::EventHandler {
  int documents = 0, second_line = 0;
  std::size_t nodes = 0;
  void node(const YAML::Mark& mark) {
    if (documents == 1 && ++nodes > kMaxYamlNodes) throw TooManyNodes{mark.line + 1};
  }
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second_line = std::max(mark.line + 1, 1);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override { node(mark); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}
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
  if (const std::string problem = input_file_problem(path, kMaxYamlFileBytes, "a YAML file"); !problem.empty())
    throw ConfigError(problem);
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::string text;
  try {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {  // e.g. the stream failing mid-read
    throw ConfigError(path + ": cannot read: " + e.what());
  }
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
