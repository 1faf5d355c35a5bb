#include "command_support.hpp"

#include <fstream>
#include <sstream>

#include "builtin_scenarios.hpp"

namespace cli {

sepdyn::ScenarioFile load(const std::string& file, const std::vector<std::string>& overrides) {
  if (file.empty()) {
    const auto& d = sepdyn::builtin::scenarios().front();
    return sepdyn::parse_scenario(d.text, d.path, overrides);
  }
  return sepdyn::load_scenario(file, overrides);
}

std::string scenario_text(const std::string& file) {
  if (file.empty()) return sepdyn::builtin::scenarios().front().text;
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace cli
