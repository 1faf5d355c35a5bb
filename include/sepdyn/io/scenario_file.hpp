#pragma once
/// \file
/// Scenario files (YAML): the model, the base, the contacts, the controller, the initial state,
/// the simulation and the outputs of one run. Documented field by field in docs/scenarios.md.
/// A file is read into a ScenarioSpec (scenario_spec.hpp), then built.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sepdyn/io/scenario_spec.hpp"
#include "sepdyn/sim/scenario.hpp"

namespace sepdyn {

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

/// Builds a scenario from its spec (scenario_spec.hpp): the model, the controllers, the system
/// and the initial state. Throws InputError "file:line: field = value: rule" for what only the
/// built model can reject: a name it does not have, a start that violates the contacts or has
/// no consistent contact modes.
ScenarioFile build_scenario(ScenarioSpec spec);

/// The system part of build_scenario: the model, the controllers and the contacts, all that a
/// run does not change. Throws InputError as build_scenario does.
std::shared_ptr<const System> build_system(const ScenarioSpec& spec);

/// build_scenario on a system already built from a spec that differs from `spec` at most in its
/// `initial` section (a sweep's worker keeps it while only the start changes): the initial
/// state, its checks and the run's settings, from `spec`. The system is shared, not copied.
ScenarioFile build_scenario(ScenarioSpec spec, std::shared_ptr<const System> system);

/// Parses scenario text: read_scenario_spec, then build_scenario. `source` names it in messages;
/// `overrides` are "key.path=value" pairs applied before parsing (--set). Throws InputError
/// "file:line: field = value: rule".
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

/// A scenario's text parsed once, for many runs that differ only in their overrides (a
/// sweep's rows): build(overrides) reads the parsed document instead of parsing the text again,
/// each override copying only the nodes on its path, and gives what parse_scenario(text,
/// source, overrides) gives, messages and their lines included. The document is immutable:
/// build may be called from several threads at once.
class ParsedScenario {
 public:
  ParsedScenario(std::string text, std::string source);
  ~ParsedScenario();
  ScenarioFile build(const std::vector<std::string>& overrides) const;
  /// build(overrides) on a system kept from an earlier build whose overrides differed from
  /// these only in the `initial` section (build_scenario's second form).
  ScenarioFile build(const std::vector<std::string>& overrides,
                     std::shared_ptr<const System> system) const;

 private:
  ScenarioSpec spec(const std::vector<std::string>& overrides) const;  // read, not built
  struct Document;
  std::string text_, source_;
  std::unique_ptr<const Document> document_;  // null when the text does not parse
};

/// Reads and parses a scenario file; relative table paths are resolved against its folder.
ScenarioFile load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace sepdyn
