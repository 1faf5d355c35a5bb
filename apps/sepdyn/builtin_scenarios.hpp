#pragma once
// The example scenarios, embedded at build time so that `sepdyn run` works from any folder.

#include <vector>

namespace sepdyn::builtin {

struct ScenarioText {
  const char* path;         // as in the repository, e.g. examples/paper/case1.yaml
  const char* description;  // its description: line
  const char* text;         // the file
};

/// Every file under examples/, the default (paper case 1) first.
const std::vector<ScenarioText>& scenarios();

}  // namespace sepdyn::builtin
