#pragma once
/// \file
/// Scenario files (YAML): the model, the base, the contacts, the controller, the initial state,
/// the simulation and the outputs of one run. Documented field by field in docs/scenarios.md.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sepdyn/sim/scenario.hpp"

namespace sepdyn {

/// Which files a run writes into its folder.
struct OutputOptions {
  bool csv = true;      ///< timeseries.csv
  bool summary = true;  ///< summary.json
  bool report = true;   ///< report.html
};

/// A parsed scenario file.
struct ScenarioFile {
  Scenario scenario;
  OutputOptions outputs;
  nlohmann::json resolved;  ///< every field as used, defaults filled in
  std::string source;       ///< the file (or "<string>")
  /// Period of the base's disturbance (s) when it is periodic (a sine profile), else 0.
  double disturbance_period = 0.0;
  /// What was accepted but is worth saying ("file:line: ..."): a sea outside its spectrum's
  /// usual range. `sepdyn run` and `check` print them.
  std::vector<std::string> warnings;
};

/// Parses scenario text. `source` names it in messages; `overrides` are "key.path=value" pairs
/// applied before parsing (--set). Throws InputError "file:line: field = value: rule".
ScenarioFile parse_scenario(const std::string& text,
                            const std::string& source,
                            const std::vector<std::string>& overrides = {});

/// The scenario text with a `linear` controller added to its controller (a list afterwards):
/// gains[i] = {actuator, coordinate, kp, kd} for every non-zero entry, reference by coordinate;
/// the initial coordinates become the reference (the feedback is local). Overrides are applied
/// first, as for parse_scenario.
std::string scenario_with_linear_feedback(const std::string& text,
                                          const std::vector<std::string>& overrides,
                                          const Model& model,
                                          const Eigen::MatrixXd& kp,
                                          const Eigen::MatrixXd& kd,
                                          const Eigen::VectorXd& reference);

/// Reads and parses a scenario file; relative table paths are resolved against its folder.
ScenarioFile load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace sepdyn
