#include "scenarios/loader/YamlDocument.h"

#include "core/Errors.h"

#include <yaml-cpp/eventhandler.h>

#include <sstream>
#include <vector>

namespace pdamp::loader {
namespace {

// Records where each document starts and where its root node is; the nodes themselves are built by
// YAML::Load afterwards.
class DocumentStarts : public YAML::EventHandler {
public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    roots.push_back(mark);
    rootSeen_ = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

  std::vector<YAML::Mark> starts; // the document's first token ('---' or its root)
  std::vector<YAML::Mark> roots;  // the document's root node

private:
  void node(const YAML::Mark& mark) {
    if (!rootSeen_ && !roots.empty()) roots.back() = mark;
    rootSeen_ = true;
  }
  bool rootSeen_ = false;
};

[[noreturn]] void syntaxError(const std::string& file, const YAML::Mark& mark, const std::string& what) {
  throw InputError(file, mark.line + 1, "", "YAML syntax error: " + what);
}

} // namespace

YAML::Node loadSingleDocument(const std::string& text, const std::string& file) {
  DocumentStarts starts;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (parser.HandleNextDocument(starts)) {
      const std::size_t n = starts.starts.size();
      if (n >= 2 && starts.starts[n - 1].pos == starts.starts[n - 2].pos) {
        const YAML::Mark& at = starts.starts[n - 1];
        const std::string token =
            at.pos >= 0 && static_cast<std::size_t>(at.pos) < text.size() ? text.substr(at.pos, 1) : "";
        syntaxError(file, at,
                    "unexpected '" + token + "' at column " + std::to_string(at.column + 1) +
                        " (it starts no key, value or list item)");
      }
    }
  } catch (const YAML::ParserException& e) {
    syntaxError(file, e.mark, e.msg);
  }
  if (starts.starts.size() > 1)
    throw InputError(file, starts.roots[1].line + 1, "",
                     "a scenario file holds one YAML document, found " +
                         std::to_string(starts.starts.size()) + " (remove the extra '---')");
  YAML::Node root;
  try {
    root = YAML::Load(text); // the first document only: the walk above has checked there is no other
  } catch (const YAML::ParserException& e) {
    syntaxError(file, e.mark, e.msg);
  }
  if (root.IsNull())
    throw InputError(
        file, 0, "",
        "the scenario is empty; required keys: name, container, particles, materials, excitation");
  return root;
}

} // namespace pdamp::loader
