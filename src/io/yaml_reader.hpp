#pragma once
// Private: typed, validated reads from a yaml-cpp node. Every read is recorded in a JSON copy of
// the scenario (with the defaults filled in), and every error names the file, the line, the
// field's full path, the value and what was expected.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "sepdyn/common/types.hpp"

namespace sepdyn::io {

/// One node of a scenario document as read: yaml-cpp's tree converted once into plain, immutable
/// nodes. A sweep's runs share one document, and a `--set` copies only the nodes on its path
/// (with_override), where a copy of yaml-cpp's tree cost a run more than its reading. Each node
/// keeps its line in the file, or the `--set` that put it in: an error in one is reported at the
/// command-line argument, not at a line of the file.
struct DocNode;
using DocPtr = std::shared_ptr<const DocNode>;
struct DocNode {
  enum class Kind { Null, Scalar, List, Map };
  Kind kind = Kind::Null;
  std::string scalar;                               // Scalar
  std::vector<DocPtr> list;                         // List
  std::vector<std::pair<std::string, DocPtr>> map;  // Map, in file order, each key once
  int line = -1;                                    // 0-based, -1 when none
  std::shared_ptr<const std::string> set_by;        // the --set's text, or null
  // the entry `key` of a map, or null
  const DocNode* find(const std::string& key) const;
};

/// A scenario text's one document (load_one_document), checked (check_structure) and converted.
/// Throws InputError "file:line: ...".
DocPtr load_document(const std::string& text, const std::string& file);

/// The document with one "a.b[2].c=value" override applied (creating map keys that do not exist).
/// Throws InputError "--set '...': ..." for a path or a value it cannot apply.
DocPtr with_override(const DocPtr& root, const std::string& assignment);

/// Whether an override's value is a plain number, which with_override takes as the scalar YAML
/// would read without parsing it.
bool is_plain_number(const std::string& text);

/// The document as a yaml-cpp tree again (to write it out).
YAML::Node to_yaml(const DocNode& node);

class Reader {
 public:
  /// `node` (and the document it is in) outlives the reader and the readers made from it.
  Reader(const DocNode* node, std::string path, std::string file, nlohmann::json* resolved);

  const std::string& path() const { return path_; }
  /// Whether this node (or its entry `key`) is a map, or a list.
  bool is_map(const std::string& key = "") const;
  bool is_list(const std::string& key) const;
  bool has(const std::string& key) const;
  /// Keys of this map that are not in `allowed` are errors (with the allowed ones listed).
  void expect_keys(const std::vector<std::string>& allowed) const;
  /// A required (or optional) sub-map.
  Reader child(const std::string& key) const;
  std::optional<Reader> optional_child(const std::string& key) const;
  /// Elements of a sequence (empty if absent and not required).
  std::vector<Reader> list(const std::string& key, bool required = false) const;
  /// Entries of a map as (key, reader) pairs, in file order.
  std::vector<std::pair<std::string, Reader>> entries() const;

  /// A number: a literal or an expression (pi, sin(pi/4), 3*pi/4, ...).
  double number(const std::string& key, std::optional<double> fallback = std::nullopt) const;
  /// A number satisfying `rule` (described by `expected`).
  double number(const std::string& key,
                std::optional<double> fallback,
                const std::function<bool(double)>& rule,
                const std::string& expected) const;
  std::string text(const std::string& key,
                   std::optional<std::string> fallback = std::nullopt) const;
  std::string choice(const std::string& key,
                     const std::vector<std::string>& options,
                     std::optional<std::string> fallback = std::nullopt) const;
  bool flag(const std::string& key, bool fallback) const;
  Vector2 vector2(const std::string& key, std::optional<Vector2> fallback = std::nullopt) const;
  std::vector<double> numbers(const std::string& key) const;
  std::vector<std::string> texts(const std::string& key) const;
  /// This node itself as a number (for list elements and map values).
  double as_number() const;

  /// Throws InputError "file:line: path.key = value: rule".
  [[noreturn]] void fail(const std::string& key,
                         const std::string& value,
                         const std::string& rule) const;
  /// Location prefix "file:line" of this node or of its key.
  std::string where(const std::string& key = "") const;

 private:
  const DocNode* at(const std::string& key) const;  // null when absent
  Reader made(const DocNode* node, std::string path) const;
  std::string field(const std::string& key) const;
  nlohmann::json& record(const std::string& key) const;
  const DocNode* node_;
  std::string path_, file_;
  nlohmann::json* resolved_;
};

/// Evaluates a numeric expression (muparser: + - * / ^, pi, e, sin, cos, tan, asin, acos, atan,
/// atan2, sqrt, exp, ln, abs). Throws InputError with `field` on a parse error.
double evaluate_expression(const std::string& text, const std::string& field);

/// The one YAML document of a scenario text (a null node if there is none). Throws InputError
/// "file:line: ..." for text that is not YAML or that holds a second document (after `---`).
YAML::Node load_one_document(const std::string& text, const std::string& file);

/// Rejects what yaml-cpp accepts but a scenario cannot mean: a key given twice in one map (yaml-cpp
/// keeps one silently), a key that is not a plain scalar (`[a]: 1`), and text that is not UTF-8.
/// Throws InputError "file:line: ...". load_document applies it.
void check_structure(const YAML::Node& node, const std::string& file);

}  // namespace sepdyn::io
