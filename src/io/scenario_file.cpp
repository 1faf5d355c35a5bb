#include "sepdyn/io/scenario_file.hpp"

#include <fstream>
#include <sstream>

#include "scenario_reading.hpp"
#include "yaml_reader.hpp"

#include "sepdyn/common/error.hpp"

namespace sepdyn {

ScenarioFile parse_scenario(const std::string& text,
                            const std::string& source,
                            const std::vector<std::string>& overrides) {
  return build_scenario(read_scenario_spec(text, source, overrides));
}

std::string scenario_with_linear_feedback(const std::string& text,
                                          const std::vector<std::string>& overrides,
                                          const Model& model,
                                          const Eigen::MatrixXd& kp,
                                          const Eigen::MatrixXd& kd,
                                          const Eigen::VectorXd& reference) {
  YAML::Node root = YAML::Load(text);
  for (const auto& o : overrides) io::apply_override(root, o);
  YAML::Node feedback;
  feedback["type"] = "linear";
  for (int a = 0; a < model.num_actuators(); ++a) {
    for (int c = 0; c < model.num_coordinates(); ++c) {
      if (kp(a, c) == 0.0 && kd(a, c) == 0.0) continue;
      YAML::Node g;
      g["actuator"] = model.actuators()[a].name;
      g["coordinate"] = model.coordinates()[c].name;
      g["kp"] = kp(a, c);
      g["kd"] = kd(a, c);
      feedback["gains"].push_back(g);
    }
  }
  for (int c = 0; c < model.num_body_coordinates(); ++c) {
    feedback["reference"][model.coordinates()[c].name] = reference[c];
    // the designed feedback is local: the run starts at the equilibrium it was designed about
    root["initial"]["q"][model.coordinates()[c].name] = reference[c];
  }
  // copies, not references: yaml-cpp's nodes alias, and a controller pushed into the list that
  // replaces it would contain itself (an anchor to its own list, which no reader can load)
  YAML::Node controllers(YAML::NodeType::Sequence);
  if (root["controller"] && root["controller"].IsSequence()) {
    controllers = YAML::Clone(root["controller"]);
  } else if (root["controller"]) {
    controllers.push_back(YAML::Clone(root["controller"]));
  }
  controllers.push_back(feedback);
  root["controller"] = controllers;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return std::string(
             "# written by sepdyn analyze --design lqr: the scenario's controller plus an LQR\n"
             "# feedback designed on its linearisation about the equilibrium, starting there\n") +
         out.c_str() + "\n";
}

struct ParsedScenario::Document {
  YAML::Node root;
};

ParsedScenario::ParsedScenario(std::string text, std::string source)
    : text_(std::move(text)), source_(std::move(source)) {
  try {
    document_ = std::make_unique<Document>(Document{io::load_one_document(text_, source_)});
  } catch (const InputError&) {
    // each build reports it, from the text
  }
}

ParsedScenario::ParsedScenario(const ParsedScenario& other)
    : ParsedScenario(other.text_, other.source_) {}

ParsedScenario::~ParsedScenario() = default;

ScenarioFile ParsedScenario::build(const std::vector<std::string>& overrides) const {
  if (document_) {
    try {
      ScenarioSpec spec =
          io::read_scenario_document(YAML::Clone(document_->root), source_, overrides);
      // the copy has no line numbers: a message or a warning comes from the text below
      if (spec.warnings.empty()) return build_scenario(std::move(spec));
    } catch (const InputError&) {
    }
  }
  return parse_scenario(text_, source_, overrides);
}

ScenarioFile load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  return build_scenario(load_scenario_spec(path, overrides));
}

}  // namespace sepdyn
