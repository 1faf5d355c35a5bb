#include "sepdyn/io/study_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "yaml_reader.hpp"
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

// a label names a folder: plain characters only, and not "." or ".."
bool plain_name(const std::string& label) {
  return !label.empty() && label.find_first_not_of('.') != std::string::npos &&
         std::all_of(label.begin(), label.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
         });
}

struct Entry {
  std::string label, file;
  std::vector<std::string> overrides;
};

std::vector<Entry> entries(const io::Reader& root, const std::string& key, bool with_file) {
  std::vector<Entry> out;
  for (const io::Reader& r : root.list(key, with_file)) {
    if (with_file) {
      r.expect_keys({"label", "file", "set"});
    } else {
      r.expect_keys({"label", "set"});
    }
    Entry e;
    e.label = r.text("label");
    if (!plain_name(e.label))
      r.fail("label", e.label, "expected a plain name (letters, digits, '.', '_', '-')");
    for (const Entry& other : out) {
      if (other.label == e.label) r.fail("label", e.label, "given twice in " + key);
    }
    if (with_file) e.file = r.text("file");
    if (r.has("set")) e.overrides = r.texts("set");
    out.push_back(std::move(e));
  }
  if (!with_file && out.empty()) out.push_back({});
  return out;
}

}  // namespace

bool is_study_text(const std::string& text) {
  // most files never name it: no second parse of a scenario before its own
  if (text.find("study") == std::string::npos) return false;
  try {
    const YAML::Node root = YAML::Load(text);
    return root.IsMap() && root["study"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

StudyFile parse_study(const std::string& text, const std::string& path) {
  const io::DocPtr root = io::load_document(text, path);
  nlohmann::json resolved;
  const io::Reader r(root.get(), "", path, &resolved);
  r.expect_keys({"study", "description", "scenarios", "variants"});
  StudyFile study;
  study.source = path;
  study.name = r.text("study");
  if (!plain_name(study.name))
    r.fail("study", study.name, "expected a plain name (letters, digits, '.', '_', '-')");
  study.description = r.text("description", "");
  const std::vector<Entry> scenarios = entries(r, "scenarios", true);
  const std::vector<Entry> variants = entries(r, "variants", false);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  const std::vector<io::Reader> listed = r.list("scenarios", true);
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    const std::string file = (folder / scenarios[s].file).string();
    if (!std::filesystem::is_regular_file(file))
      listed[s].fail("file", scenarios[s].file,
                     "no such scenario file (looked for '" + file + "')");
    for (const Entry& v : variants) {
      StudyRun run;
      // one scenario: its variants' labels alone
      run.label = v.label.empty()         ? scenarios[s].label
                  : scenarios.size() == 1 ? v.label
                                          : scenarios[s].label + "-" + v.label;
      run.scenario = file;
      run.overrides = scenarios[s].overrides;
      run.overrides.insert(run.overrides.end(), v.overrides.begin(), v.overrides.end());
      study.runs.push_back(std::move(run));
    }
  }
  return study;
}

}  // namespace sepdyn
