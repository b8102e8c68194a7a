#include "gaittune/io/strict_yaml.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/common/utf8.hpp"
#include "gaittune/io/files.hpp"

namespace gaittune::io {

namespace {

std::string where(const YAML::Mark& m) {
  return "line " + std::to_string(m.line + 1) + ", column " + std::to_string(m.column + 1);
}

// Walks the parser's events: keys per map (duplicates), the path of the current node (for messages) and the
// expanded node count (each alias counts the whole subtree its anchor names).
class Checker : public YAML::EventHandler {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents_ > 1)
      throw InputError(file_, where(m), "one YAML document (a second '---' document would be ignored)");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override { leaf(m, anchor, "", 1, false); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    leaf(m, anchor, value, 1, false);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) override {
    const auto it = sizes_.find(anchor);
    leaf(m, 0, "(alias)", it == sizes_.end() ? 1 : it->second, true);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(m, anchor, false);
  }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(m, anchor, true);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map = false;
    YAML::anchor_t anchor = 0;
    long long size = 1;  // expanded nodes, this collection included
    bool keyNext = true;
    std::string key;
    long index = -1;
    std::map<std::string, int> keys;  // key -> line (1-based)
  };

  std::string path() const {
    std::string p;
    for (const Frame& f : stack_) {
      if (f.map) {
        if (f.key.empty()) break;
        p += (p.empty() ? "" : ".") + f.key;
      } else {
        if (f.index < 0) break;
        p += "[" + std::to_string(f.index) + "]";
      }
    }
    return p;
  }

  // A new node inside the current collection: a key or a value of a map, or a sequence item.
  void child(const YAML::Mark& m, const std::string* scalarKey) {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (!f.map) {
      ++f.index;
      return;
    }
    if (f.keyNext) {
      // Every reader takes keys as text: a sequence, map or alias as a key would throw yaml-cpp's conversion
      // error deep in a reader instead of saying where the file is wrong (found by fuzz/params_fuzz.cpp).
      if (!scalarKey) throw InputError(file_, where(m), "a plain text key (a sequence, map or alias is used as a key)");
      f.key = *scalarKey;
      {
        const auto [it, fresh] = f.keys.emplace(*scalarKey, m.line + 1);
        if (!fresh)
          throw InputError(file_, path(),
                           "each key once in a map (line " + std::to_string(m.line + 1) + " repeats the key of line " +
                               std::to_string(it->second) + ")");
      }
    }
    f.keyNext = !f.keyNext;
  }

  void add(const YAML::Mark& m, long long n) {
    total_ = std::min(total_ + n, kMaxYamlNodes + 1);
    if (total_ > kMaxYamlNodes)
      throw InputError(file_, where(m),
                       "at most " + std::to_string(kMaxYamlNodes) +
                           " nodes with every alias expanded (the aliases here expand to more: an alias bomb?)");
    if (!stack_.empty()) stack_.back().size = std::min(stack_.back().size + n, kMaxYamlNodes + 1);
  }

  // A scalar, null or alias node of n expanded nodes. An alias used as a key is not checked for repeats.
  void leaf(const YAML::Mark& m, YAML::anchor_t anchor, const std::string& value, long long n, bool alias) {
    const bool isKey = !stack_.empty() && stack_.back().map && stack_.back().keyNext;
    child(m, isKey && !alias ? &value : nullptr);
    add(m, n);
    if (anchor) sizes_[anchor] = n;
  }

  void open(const YAML::Mark& m, YAML::anchor_t anchor, bool map) {
    child(m, nullptr);
    add(m, 1);
    Frame f;
    f.map = map;
    f.anchor = anchor;
    stack_.push_back(std::move(f));
  }

  void close() {
    const Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.anchor) sizes_[f.anchor] = f.size;
    // The collection's own node was counted at its start; its contents join the parent's size now.
    if (!stack_.empty()) stack_.back().size = std::min(stack_.back().size + f.size - 1, kMaxYamlNodes + 1);
  }

  std::string file_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, long long> sizes_;
  long long total_ = 0;
  int documents_ = 0;
};

}  // namespace

void checkYamlText(const std::string& text, const std::string& file) {
  requireUtf8(text, file);
  std::istringstream in(text);
  YAML::Parser parser(in);
  Checker checker(file);
  try {
    while (parser.HandleNextDocument(checker)) {
    }
  } catch (const YAML::Exception& e) {
    throw InputError(file, where(e.mark), "valid YAML (" + e.msg + ")");
  }
}

YAML::Node loadYaml(const std::string& text, const std::string& file) {
  checkYamlText(text, file);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, where(e.mark), "valid YAML (" + e.msg + ")");
  }
}

YAML::Node loadYamlFile(const std::string& path) { return loadYaml(readFile(path), path); }

}  // namespace gaittune::io
