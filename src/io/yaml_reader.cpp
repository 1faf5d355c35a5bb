#include "yaml_reader.hpp"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <unordered_map>

#include <yaml-cpp/eventhandler.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn::io {
namespace {

// a value echoed in a message, cut to 80 characters
std::string cut(const std::string& text) {
  return text.size() <= 80 ? text : text.substr(0, 77) + "...";
}

}  // namespace

double evaluate_expression(const std::string& text, const std::string& field) {
  // plain numbers first: the common case, and exact
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() && *end == '\0') return value;
  // an expression's value by its text, a thread's last few hundred: a sweep reads the same
  // scenario for every run, and muparser takes about 6 us to parse `cos(pi/4) + 0.28`
  constexpr std::size_t kRemembered = 256;
  thread_local std::unordered_map<std::string, double> values;
  if (const auto found = values.find(text); found != values.end()) return found->second;
  if (values.size() >= kRemembered) values.clear();
  try {
    // one parser a thread, its constants and functions defined once (a parser costs more to
    // set up than to evaluate a short expression)
    thread_local mu::Parser p = [] {
      mu::Parser made;
      made.DefineConst("pi", M_PI);
      made.DefineConst("e", M_E);
      made.DefineFun("atan2", static_cast<double (*)(double, double)>(std::atan2));
      return made;
    }();
    p.SetExpr(text);
    const double evaluated = p.Eval();
    values.emplace(text, evaluated);
    return evaluated;
  } catch (const mu::Parser::exception_type& e) {
    // muparser's message quotes the expression or its token: cut both
    throw InputError(detail::field_message(
        field, "'" + cut(text) + "'",
        "expected a number or an expression such as 3*pi/4 (" + cut(e.GetMsg()) + ")"));
  }
}

const DocNode* DocNode::find(const std::string& key) const {
  if (kind != Kind::Map) return nullptr;
  for (const auto& [k, v] : map) {
    if (k == key) return v.get();
  }
  return nullptr;
}

namespace {

bool present(const DocNode* n) {
  return n != nullptr && n->kind != DocNode::Kind::Null;
}

std::string scalar_text(const DocNode* n) {
  if (!present(n)) return "null";
  if (n->kind == DocNode::Kind::Scalar) return "'" + n->scalar + "'";
  if (n->kind == DocNode::Kind::List) return "a list";
  return "a map";
}

}  // namespace

Reader::Reader(const DocNode* node, std::string path, std::string file, nlohmann::json* resolved)
    : node_(node), path_(std::move(path)), file_(std::move(file)), resolved_(resolved) {}

Reader Reader::made(const DocNode* node, std::string path) const {
  return Reader(node, std::move(path), file_, resolved_);
}

std::string Reader::field(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string Reader::where(const std::string& key) const {
  const DocNode* n = key.empty() ? node_ : at(key);
  if (n == nullptr) n = node_;
  if (n->set_by) return "--set '" + cut(*n->set_by) + "'";
  return n->line >= 0 ? file_ + ":" + std::to_string(n->line + 1) : file_;
}

void Reader::fail(const std::string& key, const std::string& value, const std::string& rule) const {
  throw InputError(where(key) + ": " + field(key) + " = " + cut(value) + ": " + rule);
}

const DocNode* Reader::at(const std::string& key) const {
  return node_->find(key);
}

bool Reader::has(const std::string& key) const {
  return present(at(key));
}

bool Reader::is_map(const std::string& key) const {
  const DocNode* n = key.empty() ? node_ : at(key);
  return n != nullptr && n->kind == DocNode::Kind::Map;
}

bool Reader::is_list(const std::string& key) const {
  const DocNode* n = at(key);
  return n != nullptr && n->kind == DocNode::Kind::List;
}

nlohmann::json& Reader::record(const std::string& key) const {
  nlohmann::json* j = resolved_;
  const std::string path = field(key);
  for (std::size_t begin = 0; begin <= path.size();) {
    const std::size_t end = std::min(path.find('.', begin), path.size());
    if (end > begin) j = &(*j)[path.substr(begin, end - begin)];
    begin = end + 1;
  }
  return *j;
}

void Reader::expect_keys(const std::vector<std::string>& allowed) const {
  // a list's element read as a map (a contact, a subsystem) may be a scalar or a list in the
  // file or in a --set: say so, not that its first key is missing
  if (node_->kind == DocNode::Kind::Scalar || node_->kind == DocNode::Kind::List)
    fail("", scalar_text(node_), "expected a map");
  if (node_->kind != DocNode::Kind::Map) return;
  for (const auto& [key, value] : node_->map) {
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(key, scalar_text(value.get()), "unknown key (expected one of: " + list + ")");
    }
  }
}

Reader Reader::child(const std::string& key) const {
  const DocNode* n = at(key);
  if (!present(n)) fail(key, "missing", "a map is required here");
  if (n->kind != DocNode::Kind::Map) fail(key, scalar_text(n), "expected a map");
  return made(n, field(key));
}

std::optional<Reader> Reader::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<Reader> Reader::list(const std::string& key, bool required) const {
  const DocNode* n = at(key);
  std::vector<Reader> out;
  if (!present(n)) {
    if (required) fail(key, "missing", "a list is required here");
    return out;
  }
  if (n->kind != DocNode::Kind::List) fail(key, scalar_text(n), "expected a list");
  for (std::size_t i = 0; i < n->list.size(); ++i)
    out.push_back(made(n->list[i].get(), field(key) + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::pair<std::string, Reader>> Reader::entries() const {
  std::vector<std::pair<std::string, Reader>> out;
  if (node_->kind != DocNode::Kind::Map) return out;
  for (const auto& [key, value] : node_->map) out.emplace_back(key, made(value.get(), field(key)));
  return out;
}

double Reader::as_number() const {
  if (node_->kind != DocNode::Kind::Scalar) {
    throw InputError(where() + ": " + path_ + " = " + scalar_text(node_) + ": expected a number");
  }
  try {
    return evaluate_expression(node_->scalar, path_);
  } catch (const InputError& e) {
    throw InputError(where() + ": " + e.what());
  }
}

double Reader::number(const std::string& key, std::optional<double> fallback) const {
  const DocNode* n = at(key);
  double v = 0.0;
  if (!present(n)) {
    if (!fallback) fail(key, "missing", "a number is required here");
    v = *fallback;
  } else {
    v = made(n, field(key)).as_number();
    if (!std::isfinite(v)) fail(key, scalar_text(n), "must be finite");
  }
  record(key) = v;
  return v;
}

double Reader::number(const std::string& key,
                      std::optional<double> fallback,
                      const std::function<bool(double)>& rule,
                      const std::string& expected) const {
  const double v = number(key, fallback);
  if (!rule(v)) {
    std::ostringstream value;
    value.precision(15);
    value << v;
    fail(key, value.str(), expected);
  }
  return v;
}

std::string Reader::text(const std::string& key, std::optional<std::string> fallback) const {
  const DocNode* n = at(key);
  std::string v;
  if (!present(n)) {
    if (!fallback) fail(key, "missing", "a text value is required here");
    v = *fallback;
  } else {
    if (n->kind != DocNode::Kind::Scalar) fail(key, scalar_text(n), "expected a text value");
    v = n->scalar;
  }
  record(key) = v;
  return v;
}

std::string Reader::choice(const std::string& key,
                           const std::vector<std::string>& options,
                           std::optional<std::string> fallback) const {
  const std::string v = text(key, std::move(fallback));
  for (const auto& o : options) {
    if (o == v) return v;
  }
  std::string list;
  for (const auto& o : options) list += (list.empty() ? "" : ", ") + o;
  fail(key, "'" + v + "'", "expected one of: " + list);
}

bool Reader::flag(const std::string& key, bool fallback) const {
  const DocNode* n = at(key);
  bool v = fallback;
  if (present(n)) {
    if (n->kind != DocNode::Kind::Scalar) fail(key, scalar_text(n), "expected true or false");
    try {
      v = YAML::Node(n->scalar).as<bool>();  // YAML's spellings: true, yes, on, ...
    } catch (const YAML::Exception&) {
      fail(key, scalar_text(n), "expected true or false");
    }
  }
  record(key) = v;
  return v;
}

Vector2 Reader::vector2(const std::string& key, std::optional<Vector2> fallback) const {
  const DocNode* n = at(key);
  Vector2 v;
  if (!present(n)) {
    if (!fallback) fail(key, "missing", "a pair [x, y] is required here");
    v = *fallback;
  } else {
    if (n->kind != DocNode::Kind::List || n->list.size() != 2)
      fail(key, scalar_text(n), "expected a pair [x, y]");
    for (int i = 0; i < 2; ++i)
      v[i] = made(n->list[static_cast<std::size_t>(i)].get(),
                  field(key) + "[" + std::to_string(i) + "]")
                 .as_number();
  }
  record(key) = {v.x(), v.y()};
  return v;
}

std::vector<double> Reader::numbers(const std::string& key) const {
  const DocNode* n = at(key);
  if (!present(n)) fail(key, "missing", "a list of numbers is required here");
  if (n->kind != DocNode::Kind::List) fail(key, scalar_text(n), "expected a list of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < n->list.size(); ++i)
    v.push_back(made(n->list[i].get(), field(key) + "[" + std::to_string(i) + "]").as_number());
  record(key) = v;
  return v;
}

std::vector<std::string> Reader::texts(const std::string& key) const {
  const DocNode* n = at(key);
  if (!present(n)) fail(key, "missing", "a list of names is required here");
  if (n->kind != DocNode::Kind::List) fail(key, scalar_text(n), "expected a list of names");
  std::vector<std::string> v;
  for (const DocPtr& e : n->list) {
    if (e->kind != DocNode::Kind::Scalar)
      fail(key, scalar_text(e.get()), "expected a list of names");
    v.push_back(e->scalar);
  }
  record(key) = v;
  return v;
}

namespace {

// true if `text` is well-formed UTF-8 (no overlong forms, no surrogates, at most U+10FFFF)
bool valid_utf8(const std::string& text) {
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const unsigned char* end = p + text.size();
  while (p < end) {
    const unsigned c = *p;
    int extra = 0;
    unsigned minimum = 0, code = 0;
    if (c < 0x80) {
      ++p;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1, minimum = 0x80, code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2, minimum = 0x800, code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3, minimum = 0x10000, code = c & 0x07;
    } else {
      return false;
    }
    if (end - p <= extra) return false;
    for (int k = 1; k <= extra; ++k) {
      if ((p[k] & 0xC0) != 0x80) return false;
      code = (code << 6) | (p[k] & 0x3F);
    }
    if (code < minimum || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    p += extra + 1;
  }
  return true;
}

std::string where(const YAML::Node& node, const std::string& file) {
  return file + ":" + std::to_string(node.Mark().line + 1);
}

// Counts the documents the parser reports and remembers where the second one starts.
class DocumentCounter final : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark second;
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&,
                const std::string&,
                YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&,
                       const std::string&,
                       YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&,
                  const std::string&,
                  YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// A line that starts with "---" or "...": the only way to a second document.
bool has_document_marker(const std::string& text) {
  for (std::size_t at = 0; at < text.size();) {
    if (text.compare(at, 3, "---") == 0 || text.compare(at, 3, "...") == 0) return true;
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return false;
}

}  // namespace

YAML::Node load_one_document(const std::string& text, const std::string& file) {
  try {
    // Not YAML::LoadAll: yaml-cpp 0.7's loops forever, allocating, on a stream that starts with a
    // stray ',' (yaml-cpp issue #1040; found by fuzz/scenario_fuzzer). The parser is asked for
    // two documents at most.
    YAML::Node root = YAML::Load(text);
    // a second document needs a marker line ("---" or "...") at the start of a line: without
    // one the second parse, which costs as much as the first, is skipped
    if (!has_document_marker(text)) return root;
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    for (int i = 0; i < 2 && parser.HandleNextDocument(counter); ++i) {
    }
    if (counter.documents > 1 && root.IsMap()) {
      throw InputError(file + ":" + std::to_string(counter.second.line + 1) +
                       ": a second YAML document (after ---): a scenario file holds one");
    }
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

void check_structure(const YAML::Node& node, const std::string& file) {
  if (node.IsScalar()) {
    if (!valid_utf8(node.Scalar()))
      throw InputError(where(node, file) + ": text that is not valid UTF-8");
    return;
  }
  if (node.IsSequence()) {
    for (const auto& element : node) check_structure(element, file);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) {
      throw InputError(where(entry.first, file) +
                       ": a map key must be a plain name, not a list or a map");
    }
    check_structure(entry.first, file);
    const std::string& key = entry.first.Scalar();
    const auto [at, fresh] = seen.emplace(key, entry.first.Mark().line + 1);
    if (!fresh) {
      throw InputError(where(entry.first, file) + ": " + cut(key) +
                       " is given twice (first on line " + std::to_string(at->second) + ")");
    }
    check_structure(entry.second, file);
  }
}

namespace {

// yaml-cpp's (checked) tree as plain nodes; `set_by` marks every node of a --set's value
DocPtr convert(const YAML::Node& node, const std::shared_ptr<const std::string>& set_by) {
  auto out = std::make_shared<DocNode>();
  out->line = set_by ? -1 : node.Mark().line;
  out->set_by = set_by;
  if (node.IsScalar()) {
    out->kind = DocNode::Kind::Scalar;
    out->scalar = node.Scalar();
  } else if (node.IsSequence()) {
    out->kind = DocNode::Kind::List;
    out->list.reserve(node.size());
    for (const YAML::Node& element : node) out->list.push_back(convert(element, set_by));
  } else if (node.IsMap()) {
    out->kind = DocNode::Kind::Map;
    out->map.reserve(node.size());
    for (const auto& entry : node)
      out->map.emplace_back(entry.first.Scalar(), convert(entry.second, set_by));
  }
  return out;
}

// The node at parts[k..] below `node` (null: absent) replaced by `value`: the nodes on the path
// are copies, every other node is shared with the document.
DocPtr replaced(const DocNode* node,
                const std::vector<std::string>& parts,
                std::size_t k,
                const DocPtr& value,
                const std::string& assignment) {
  if (k == parts.size()) return value;
  const std::string& part = parts[k];
  if (part[0] == '[') {
    const std::string digits = part.substr(1);
    // a plain index, short enough to be one (no sign, no letters, no overflow)
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      throw InputError("--set '" + cut(assignment) + "': [" + cut(digits) +
                       "] is not a list index (expected [0], [1], ...)");
    }
    const std::size_t index = std::stoul(digits);
    const bool is_list = node != nullptr && node->kind == DocNode::Kind::List;
    if (!is_list || index >= node->list.size()) {
      std::string list;
      for (std::size_t i = 0; i < k; ++i)
        list += (i && parts[i][0] != '[' ? "." : "") + parts[i] + (parts[i][0] == '[' ? "]" : "");
      throw InputError("--set '" + cut(assignment) + "': " + list + " has no element [" + digits +
                       "] (" +
                       (is_list ? "it has " + std::to_string(node->list.size())
                                : std::string("it is not a list in the file")) +
                       "; --set changes the elements a list has, write new ones in the file)");
    }
    auto copy = std::make_shared<DocNode>(*node);
    copy->list[index] = replaced(node->list[index].get(), parts, k + 1, value, assignment);
    return copy;
  }
  if (node != nullptr && node->kind != DocNode::Kind::Null && node->kind != DocNode::Kind::Map)
    throw InputError("--set '" + assignment + "': " + part + " is not inside a map");
  // an absent or empty node becomes a map, with no line of its own (as yaml-cpp made it)
  auto copy = node != nullptr && node->kind == DocNode::Kind::Map ? std::make_shared<DocNode>(*node)
                                                                  : std::make_shared<DocNode>();
  copy->kind = DocNode::Kind::Map;
  for (auto& [key, child] : copy->map) {
    if (key == part) {
      child = replaced(child.get(), parts, k + 1, value, assignment);
      return copy;
    }
  }
  copy->map.emplace_back(part, replaced(nullptr, parts, k + 1, value, assignment));
  return copy;
}

}  // namespace

DocPtr load_document(const std::string& text, const std::string& file) {
  const YAML::Node root = load_one_document(text, file);
  check_structure(root, file);
  return convert(root, nullptr);
}

bool is_plain_number(const std::string& text) {
  // digits, signs, points and exponents only, and all of it a number (not YAML's "---" or "...")
  if (text.empty() || text.find_first_not_of("0123456789.eE+-") != std::string::npos) return false;
  char* end = nullptr;
  (void)std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

DocPtr with_override(const DocPtr& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set '" + assignment + "': expected key=value, e.g. controller.kp=600");
  }
  const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  // split a.b[2].c into keys and indices
  std::vector<std::string> parts;
  std::string part;
  for (char ch : path) {
    if (ch == '.' || ch == '[') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
      if (ch == '[') part = "[";
    } else if (ch != ']') {
      part += ch;
    }
  }
  if (!part.empty()) parts.push_back(part);
  if (parts.empty())
    throw InputError("--set '" + cut(assignment) + "': expected key=value, e.g. controller.kp=600");
  auto set_by = std::make_shared<const std::string>(assignment);
  // a plain number (what each run of a sweep sets) is the scalar YAML reads, without its parser
  // (which cost a sweep's run a third of reading its whole scenario)
  if (is_plain_number(text)) {
    auto scalar = std::make_shared<DocNode>();
    scalar->kind = DocNode::Kind::Scalar;
    scalar->scalar = text;
    scalar->set_by = std::move(set_by);
    return replaced(root.get(), parts, 0, scalar, assignment);
  }
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("--set '" + cut(assignment) + "': the value '" + cut(text) +
                     "' is not valid YAML (" + e.msg + ")");
  }
  check_structure(value, "--set '" + cut(assignment) + "'");
  return replaced(root.get(), parts, 0, convert(value, set_by), assignment);
}

YAML::Node to_yaml(const DocNode& node) {
  switch (node.kind) {
    case DocNode::Kind::Scalar:
      return YAML::Node(node.scalar);
    case DocNode::Kind::List: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const DocPtr& e : node.list) out.push_back(to_yaml(*e));
      return out;
    }
    case DocNode::Kind::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& [key, value] : node.map) out[key] = to_yaml(*value);
      return out;
    }
    case DocNode::Kind::Null:
      break;
  }
  return YAML::Node(YAML::NodeType::Null);
}

}  // namespace sepdyn::io
