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

/// The nodes a `--set` put into the tree (each with every node below it), and its text: an error
/// in one is reported at the command-line argument, not at a line of the file.
using OverrideOrigins = std::vector<std::pair<YAML::Node, std::string>>;

class Reader {
 public:
  Reader(YAML::Node node,
         std::string path,
         std::string file,
         nlohmann::json* resolved,
         std::shared_ptr<const OverrideOrigins> overrides = nullptr);

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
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
  YAML::Node at(const std::string& key) const;
  std::string field(const std::string& key) const;
  nlohmann::json& record(const std::string& key) const;
  YAML::Node node_;
  std::string path_, file_;
  nlohmann::json* resolved_;
  std::shared_ptr<const OverrideOrigins> overrides_;
};

/// Evaluates a numeric expression (muparser: + - * / ^, pi, e, sin, cos, tan, asin, acos, atan,
/// atan2, sqrt, exp, ln, abs). Throws InputError with `field` on a parse error.
double evaluate_expression(const std::string& text, const std::string& field);

/// The one YAML document of a scenario text (a null node if there is none). Throws InputError
/// "file:line: ..." for text that is not YAML or that holds a second document (after `---`).
YAML::Node load_one_document(const std::string& text, const std::string& file);

/// Rejects what yaml-cpp accepts but a scenario cannot mean: a key given twice in one map (yaml-cpp
/// keeps one silently), a key that is not a plain scalar (`[a]: 1`), and text that is not UTF-8.
/// Throws InputError "file:line: ...".
void check_structure(const YAML::Node& node, const std::string& file);

/// Applies "a.b[2].c=value" overrides to a YAML tree (creating map keys that do not exist); the
/// nodes it puts in are added to `origins` if given.
void apply_override(YAML::Node& root,
                    const std::string& assignment,
                    OverrideOrigins* origins = nullptr);

}  // namespace sepdyn::io
