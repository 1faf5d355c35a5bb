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
  io::DocPtr document = io::load_document(text, "<scenario>");
  for (const auto& o : overrides) document = io::with_override(document, o);
  YAML::Node root = io::to_yaml(*document);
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
  io::DocPtr root;
};

ParsedScenario::ParsedScenario(std::string text, std::string source)
    : text_(std::move(text)), source_(std::move(source)) {
  try {
    document_ = std::make_unique<const Document>(Document{io::load_document(text_, source_)});
  } catch (const InputError&) {
    // each build reports it, from the text
  }
}

ParsedScenario::~ParsedScenario() = default;

ScenarioSpec ParsedScenario::spec(const std::vector<std::string>& overrides) const {
  // the document is shared, not copied: a --set copies the nodes on its path alone, and every
  // node keeps its line for the messages
  if (document_) return io::read_scenario_document(document_->root, source_, overrides);
  return read_scenario_spec(text_, source_, overrides);
}

ScenarioFile ParsedScenario::build(const std::vector<std::string>& overrides) const {
  return build_scenario(spec(overrides));
}

ScenarioFile ParsedScenario::build(const std::vector<std::string>& overrides,
                                   std::shared_ptr<const System> system) const {
  return build_scenario(spec(overrides), std::move(system));
}

ScenarioFile load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  return build_scenario(load_scenario_spec(path, overrides));
}

}  // namespace sepdyn
