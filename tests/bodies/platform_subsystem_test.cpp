// The paper biped expressed as two subsystems: the platform a described body whose root
// coordinate is prescribed (the reduction of Eq. 9-11 applied to a subsystem rather than to
// `base:`), the biped a built-in subsystem whose feet stand on the platform body's surface. The
// paper's four cases, rewritten so, must give today's results to 1e-10; and a heaving platform
// body must move the biped as a heaving base does.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

std::string source(const std::string& file) {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/" + file;
}

std::string prefixed(const std::string& name) {
  return "biped/" + name;
}

// The scenario with its `model:` replaced by two subsystems: `platform` (a massless body `deck`
// on a floating root joint whose one coordinate yp follows `heave`) and `biped` (the built-in,
// its names prefixed), every contact on the deck, every name the controller and the initial
// state use prefixed. The base keeps its spin: the spinning frame is every subsystem's.
std::string as_two_subsystems(const std::string& file, const std::string& heave) {
  YAML::Node root = YAML::LoadFile(file);
  YAML::Node biped;
  biped["name"] = "biped";
  biped["builtin"] = root["model"]["builtin"];
  if (root["model"]["parameters"]) biped["parameters"] = root["model"]["parameters"];
  const YAML::Node platform = YAML::Load(
      "{name: platform, bodies: [{name: deck, mass: 0, inertia: 0}],"
      " joints: [{type: floating, child: deck, coordinates: {y: yp},"
      "           drive: {yp: {mode: prescribed, profile: " +
      heave + "}}}]}");
  root.remove("model");
  root["subsystems"].push_back(platform);
  root["subsystems"].push_back(biped);
  for (YAML::Node c : root["contacts"]) {
    c["name"] = prefixed(c["name"].as<std::string>());
    c["point"] = prefixed(c["point"].as<std::string>());
    c["surface"] = "deck";
  }
  // a fresh list: yaml-cpp's nodes alias, and assigning to one rewrites what it refers to
  YAML::Node controllers(YAML::NodeType::Sequence);
  if (root["controller"].IsSequence()) {
    for (const auto& c : root["controller"]) controllers.push_back(YAML::Clone(c));
  } else {
    controllers.push_back(YAML::Clone(root["controller"]));
  }
  for (YAML::Node c : controllers) {
    const std::string type = c["type"].as<std::string>();
    if (type == "hip-pd") c["subsystem"] = "biped";
    for (const char* key : {"actuators", "coordinates"}) {
      if (!c[key]) continue;
      YAML::Node names(YAML::NodeType::Sequence);
      for (const auto& n : c[key]) names.push_back(prefixed(n.as<std::string>()));
      c[key] = names;
    }
    for (const char* key : {"actuator", "coordinate"})
      if (c[key]) c[key] = prefixed(c[key].as<std::string>());
    if (c["reference"] && c["reference"].IsMap()) {
      YAML::Node reference;
      for (const auto& kv : c["reference"])
        reference[prefixed(kv.first.as<std::string>())] = kv.second;
      c["reference"] = reference;
    }
  }
  root["controller"] = controllers;
  YAML::Node q;
  for (const auto& kv : root["initial"]["q"]) q[prefixed(kv.first.as<std::string>())] = kv.second;
  root["initial"]["q"] = q;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return out.c_str();
}

struct Runs {
  SimulationResult base, subsystems;
};

Runs run_both(const std::string& file, const std::string& base_text, const std::string& heave) {
  const ScenarioFile today = parse_scenario(base_text, file);
  const ScenarioFile two = parse_scenario(as_two_subsystems(file, heave), file);
  Runs r{run(today.scenario), run(two.scenario)};
  EXPECT_TRUE(r.base.completed) << r.base.error;
  EXPECT_TRUE(r.subsystems.completed) << r.subsystems.error;
  return r;
}

// every column of today's run against its twin (the same name, or the biped's prefixed one);
// (the platform stands still here, so every coordinate is the same in both)
double compare(const Runs& r, int& compared) {
  const Trajectory& a = r.base.trajectory;
  const Trajectory& b = r.subsystems.trajectory;
  EXPECT_EQ(a.num_rows(), b.num_rows());
  double worst = 0.0;
  compared = 0;
  const auto has = [&](const std::string& n) {
    const auto& names = b.names();
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  for (const std::string& name : a.names()) {
    if (name == "t") continue;
    const std::string twin = has(prefixed(name)) ? prefixed(name) : has(name) ? name : "";
    if (twin.empty()) continue;
    ++compared;
    for (std::size_t i = 0; i < std::min(a.num_rows(), b.num_rows()); ++i) {
      const double d = std::abs(a.at(i, name) - b.at(i, twin));
      worst = std::max(worst, d);
      if (d > 1e-10) {
        ADD_FAILURE() << name << " at t = " << a.at(i, 0) << ": " << a.at(i, name) << " vs "
                      << b.at(i, twin);
        return worst;
      }
    }
  }
  return worst;
}

TEST(PlatformSubsystem, ThePapersFourCasesAsTwoSubsystemsGiveTodaysResults) {
  for (const char* name : {"case1", "case2", "case3", "case4"}) {
    SCOPED_TRACE(name);
    const std::string file = source(std::string("paper/") + name + ".yaml");
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const Runs r = run_both(file, text, "{type: constant, value: 0}");
    int compared = 0;
    compare(r, compared);
    // every coordinate, support force, torque and energy column has its twin
    EXPECT_GE(compared, 20);
    ASSERT_EQ(r.base.events.size(), r.subsystems.events.size());
  }
}

// the platform rising 5 cm, rest to rest, in its first 2 s: as a prescribed `base.y` it moves the
// biped's base frame, as a prescribed deck body it moves the surface the feet stand on; the biped's
// world height is y + yb in the first and y in the second, and every force is the same
TEST(PlatformSubsystem, AHeavingPlatformBodyMovesTheBipedAsAHeavingBase) {
  const std::string file = source("paper/case1.yaml");
  const std::string heave = "{type: smooth_ramp, from: 0, to: 0.05, start: 0, duration: 2}";
  YAML::Node root = YAML::LoadFile(file);
  root["base"]["y"] = YAML::Load("{mode: prescribed, profile: " + heave + "}");
  YAML::Emitter out;
  out << root;
  const Runs r = run_both(file, out.c_str(), heave);
  const Trajectory& a = r.base.trajectory;
  const Trajectory& b = r.subsystems.trajectory;
  ASSERT_EQ(a.num_rows(), b.num_rows());
  std::map<std::string, double> worst;
  for (std::size_t i = 0; i < a.num_rows(); ++i) {
    const double t = a.at(i, 0);
    ASSERT_NEAR(b.at(i, "yp"), a.at(i, "yb"), 1e-15) << t;
    worst["y"] = std::max(worst["y"], std::abs(a.at(i, "y") + a.at(i, "yb") - b.at(i, "biped/y")));
    for (const char* column :
         {"x", "th1", "th2", "th3", "foot2.normal", "foot2.shear", "foot3.normal", "foot3.shear",
          "foot2.lateral", "foot3.lateral", "foot2.gap", "foot3.gap"}) {
      const double d = std::abs(a.at(i, column) - b.at(i, prefixed(column)));
      worst[column] = std::max(worst[column], d);
    }
  }
  for (const auto& [column, d] : worst) {
    // the two integrate different variables (the biped's height over the base, or in the
    // plane), so their steps, and the constraint drift the solve corrects, differ at round-off;
    // seen: 2.3e-10 rad in th1, 1.1e-7 N in a shear. Coordinates to 1e-9 (m, rad), forces and
    // gaps to 1e-9 of the weight (740 N)
    const bool force = column.find('.') != std::string::npos;
    EXPECT_LT(d, force ? 7.4e-7 : 1e-9) << column;
  }
}

}  // namespace
}  // namespace sepdyn
