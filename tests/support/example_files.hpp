#pragma once
// The example scenario files under examples/, for the tests that check a property of every one.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sepdyn/io/study_file.hpp"

namespace sepdyn::test {

/// Every examples/**/*.yaml that is a scenario, sorted (study files, which list runs of other
/// scenarios, left out). Needs SEPDYN_SOURCE_DIR, as every test that reads examples does.
inline std::vector<std::string> example_scenarios() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(SEPDYN_SOURCE_DIR) / "examples")) {
    if (e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    if (!is_study_text(text.str())) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sepdyn::test
