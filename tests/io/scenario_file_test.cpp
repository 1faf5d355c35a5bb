// Scenario files: what they build, and one error message per rule, each naming the file, the
// line, the field, the value and what was expected.

#include "sepdyn/io/scenario_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "support/test_models.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

constexpr char kCase1[] = R"(name: t
description: "test"
model:
  builtin: paper-biped
base:
  spin:
    profile: {type: constant_rate, rate: 1.0}
contacts:
  - {name: foot2, point: foot2, at: [sin(pi/4), 0]}
  - {name: foot3, point: foot3, at: [-sin(pi/4), 0]}
controller: {type: hip-pd, kp: 400, kd: 40}
initial:
  q: {x: 0, y: cos(pi/4) + 0.28, th1: 0, th2: 3*pi/4, th3: 5*pi/4}
simulation: {end_time: 1, output_interval: 0.1}
)";

std::string with(const std::string& from, const std::string& to) {
  std::string text = kCase1;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return text;
}

void expect_error(const std::string& text,
                  const std::string& message,
                  const std::vector<std::string>& overrides = {}) {
  EXPECT_THAT([&] { parse_scenario(text, "case.yaml", overrides); },
              ThrowsMessage<InputError>(HasSubstr(message)));
}

TEST(ScenarioFile, BuildsThePaperCase) {
  const ScenarioFile f = parse_scenario(kCase1, "case.yaml");
  const Model& m = f.scenario.system->model();
  EXPECT_EQ(m.num_coordinates(), 6);
  EXPECT_EQ(f.scenario.system->contacts().size(), 2u);
  EXPECT_NEAR(f.scenario.q0[3], 3 * std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR(f.scenario.qd0[5], 1.0, 1e-15);  // betad from the profile
  EXPECT_DOUBLE_EQ(f.scenario.simulation.end_time, 1.0);
  // the resolved scenario records the defaults it used
  EXPECT_EQ(f.resolved["simulation"]["integrator"], "cvode-bdf");
  EXPECT_DOUBLE_EQ(f.resolved["simulation"]["rtol"].get<double>(), 1e-8);
  EXPECT_DOUBLE_EQ(f.resolved["controller"]["kp"].get<double>(), 400.0);
}

TEST(ScenarioFile, ChoosesTheExplicitRungeKuttaTable) {
  const ScenarioFile d = parse_scenario(kCase1, "case.yaml", {"simulation.integrator=arkode-erk"});
  EXPECT_EQ(d.scenario.simulation.integrator.erk_method, ErkMethod::Verner65);
  EXPECT_EQ(d.resolved["simulation"]["erk_method"], "verner-6-5");
  const ScenarioFile f = parse_scenario(
      kCase1, "case.yaml",
      {"simulation.integrator=arkode-erk", "simulation.erk_method=dormand-prince-5-4"});
  EXPECT_EQ(f.scenario.simulation.integrator.erk_method, ErkMethod::DormandPrince54);
  expect_error(kCase1,
               "simulation.erk_method = 'rk45': expected one of: verner-6-5, dormand-prince-5-4, "
               "fehlberg-7-8",
               {"simulation.erk_method=rk45"});
}

TEST(ScenarioFile, OverridesChangeFields) {
  const ScenarioFile f =
      parse_scenario(kCase1, "case.yaml", {"controller.kp=600", "simulation.end_time=2"});
  EXPECT_DOUBLE_EQ(f.resolved["controller"]["kp"].get<double>(), 600.0);
  EXPECT_DOUBLE_EQ(f.scenario.simulation.end_time, 2.0);
  const ScenarioFile g = parse_scenario(kCase1, "case.yaml", {"contacts[0].friction_static=0.5"});
  EXPECT_DOUBLE_EQ(g.scenario.system->contacts()[0].spec.friction_static, 0.5);
  EXPECT_THAT([] { parse_scenario(kCase1, "case.yaml", {"controller.kp"}); },
              ThrowsMessage<InputError>(HasSubstr("--set 'controller.kp': expected key=value")));
  EXPECT_THAT([] { parse_scenario(kCase1, "case.yaml", {"contacts[5].at=[0,0]"}); },
              ThrowsMessage<InputError>(HasSubstr("contacts has no element [5] (it has 2")));
  // an override with a misspelt key is caught like any unknown key
  expect_error(kCase1,
               "controller.kpp = '600': unknown key (expected one of: type, kp, kd, subsystem)",
               {"controller.kpp=600"});
  // an error in a value a --set gave is located at the argument, not at a line of the file
  EXPECT_THAT([] { parse_scenario(kCase1, "case.yaml", {"simulation.end_time=-1"}); },
              ThrowsMessage<InputError>(
                  StartsWith("--set 'simulation.end_time=-1': simulation.end_time = -1")));
  EXPECT_THAT([] { parse_scenario(kCase1, "case.yaml", {"simulation={end_time: -1}"}); },
              ThrowsMessage<InputError>(StartsWith("--set 'simulation={end_time: -1}'")));
  EXPECT_THAT([] { parse_scenario(kCase1, "case.yaml", {"controller.kp=abc"}); },
              ThrowsMessage<InputError>(StartsWith("--set 'controller.kp=abc': controller.kp")));
  // also inside a list's element (it used to be put at the file's first line)
  EXPECT_THAT([] { parse_scenario(kCase1, "case.yaml", {"contacts[0].friction_static=-1"}); },
              ThrowsMessage<InputError>(StartsWith(
                  "--set 'contacts[0].friction_static=-1': contacts[0].friction_static = -1")));
}

TEST(ScenarioFileErrors, UnknownKey) {
  expect_error(
      with("simulation: {end_time: 1", "simulation: {end_tme: 1"),
      "case.yaml:14: simulation.end_tme = '1': unknown key (expected one of: start_time, end_time");
  expect_error(with("name: t", "nmae: t"), "case.yaml:1: nmae = 't': unknown key");
}

// a path that is not a readable file says which it is: missing, or a folder (a folder opens as a
// stream on Linux and read as an empty document, "not a YAML map")
TEST(ScenarioFileErrors, AMissingFileOrAFolder) {
  EXPECT_THAT([] { (void)load_scenario("no-such-scenario.yaml"); },
              ThrowsMessage<InputError>(
                  HasSubstr("scenario file 'no-such-scenario.yaml': cannot be opened")));
  const std::string folder = std::string(SEPDYN_SOURCE_DIR) + "/examples";
  EXPECT_THAT([&] { (void)load_scenario(folder); },
              ThrowsMessage<InputError>(HasSubstr("'" + folder + "': is a folder")));
}

TEST(ScenarioFileErrors, WrongType) {
  expect_error(with("end_time: 1", "end_time: soon"),
               "case.yaml:14: simulation.end_time = 'soon': expected a number or an expression");
  expect_error(with("at: [sin(pi/4), 0]", "at: 0.7"),
               "contacts[0].at = '0.7': expected a pair [x, y]");
  expect_error(with("controller: {type: hip-pd, kp: 400, kd: 40}", "controller: 5"),
               "case.yaml:11: controller = '5': expected a map");
  // a list's element that is not a map is named as such, not by its first missing key
  expect_error(with("  - {name: foot3, point: foot3, at: [-sin(pi/4), 0]}", "  - 3"),
               "case.yaml:10: contacts[1] = '3': expected a map");
  expect_error(with("  - {name: foot3, point: foot3, at: [-sin(pi/4), 0]}", "  - [a, b]"),
               "case.yaml:10: contacts[1] = a list: expected a map");
}

TEST(ScenarioFileErrors, MissingField) {
  expect_error(with("model:\n  builtin: paper-biped\n", ""),
               "model = missing: a map is required here");
  expect_error(with(", at: [sin(pi/4), 0]}", "}"),
               "case.yaml:9: contacts[0].at = missing: a pair [x, y] is required here");
  expect_error(with("profile: {type: constant_rate, rate: 1.0}", "profile: {type: constant_rate}"),
               "case.yaml:7: base.spin.profile.rate = missing: a number is required here");
}

TEST(ScenarioFileErrors, NonPhysicalValues) {
  expect_error(with("builtin: paper-biped", "builtin: paper-biped\n  parameters: {m1: -50}"),
               "case.yaml:5: model.parameters.m1 = -50: must be > 0 (kg)");
  expect_error(with("output_interval: 0.1", "output_interval: 0"),
               "simulation.output_interval = 0: must be > 0 (s)");
  expect_error(with("end_time: 1", "end_time: -1"),
               "simulation.end_time = -1: must be > start_time (s)");
  expect_error(with("spin:\n", "spin:\n    mode: dynamic\n"),
               "base.spin.inertia = missing: a number is required here");
}

TEST(ScenarioFileErrors, UnknownNames) {
  expect_error(
      with("type: hip-pd", "type: pid"),
      "case.yaml:11: controller.type = 'pid': expected one of: none, hip-pd, coactivation");
  expect_error(with("th1: 0, th2", "phi: 0, th2"),
               "initial.q.phi = 'phi': unknown coordinate of model 'paper-biped' (known: x, y, "
               "th1, th2, th3, beta)");
  expect_error(with("point: foot2", "point: toe"), "contacts.foot2.point = 'toe': unknown point");
  expect_error(with("builtin: paper-biped", "builtin: quadruped"),
               "model.builtin = 'quadruped': expected one of: paper-biped");
}

TEST(ScenarioFileErrors, BadExpressionAndYaml) {
  expect_error(with("th2: 3*pi/4", "th2: 3*pie/4"),
               "initial.q.th2 = '3*pie/4': expected a number or an expression");
  // read again (the values of expressions are remembered): the same error, not a stale value
  expect_error(with("th2: 3*pi/4", "th2: 3*pie/4"),
               "initial.q.th2 = '3*pie/4': expected a number or an expression");
  expect_error("name: [unclosed\n", "case.yaml:2: not valid YAML");
}

// an expression read many times (a sweep reads its scenario for every run) has one value,
// the exact one, whichever field it is in
TEST(ScenarioFile, AnExpressionReadAgainHasTheSameValue) {
  for (int k = 0; k < 3; ++k) {
    const ScenarioFile f = parse_scenario(kCase1, "case.yaml");
    EXPECT_EQ(f.scenario.q0[1], std::cos(std::numbers::pi / 4) + 0.28);  // y
    EXPECT_EQ(f.scenario.q0[3], 3 * std::numbers::pi / 4);               // th2
  }
}

TEST(ScenarioFile, InitialStateMustSatisfyTheContacts) {
  const std::string off = with("th2: 3*pi/4", "th2: 3*pi/4 + 0.01");
  expect_error(off, "case.yaml:13: initial = the state given: violates the contacts by 0.0071");
  expect_error(off, "foot2: gap [");
  expect_error(off, "or set initial.project: true");
}

TEST(ScenarioFile, ProjectionMovesTheStateOntoTheContacts) {
  const std::string off = with("th2: 3*pi/4", "th2: 3*pi/4 + 0.01");
  const ScenarioFile f = parse_scenario(off, "case.yaml", {"initial.project=true"});
  // both feet back on their pins: the legs return to the symmetric stance
  EXPECT_NEAR(f.scenario.q0[3] + f.scenario.q0[4], 2 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(std::sin(f.scenario.q0[3]), std::sin(std::numbers::pi / 4), 1e-9);
}

}  // namespace
}  // namespace sepdyn

namespace sepdyn {
namespace {

// the biped's own contacts come after the file's, separated; base.extent ends the platform
// contacts that give no extent of their own, measured from their own points
TEST(ScenarioFile, BodyContactsAndThePlatformsExtent) {
  const ScenarioFile f = parse_scenario(with("  spin:\n", "  extent: [-2, 1]\n  spin:\n"),
                                        "case.yaml", {"model.body_contacts.friction=0.8"});
  const auto& contacts = f.scenario.system->contacts();
  ASSERT_EQ(contacts.size(), 10u);
  EXPECT_EQ(contacts[2].spec.name, "hip");
  EXPECT_EQ(contacts[2].spec.mode, ContactMode::Separated);
  EXPECT_DOUBLE_EQ(contacts[2].spec.friction_static, 0.8);
  EXPECT_DOUBLE_EQ(contacts[2].spec.extent[1], 1.0);
  const double s = std::sin(std::numbers::pi / 4);
  EXPECT_NEAR(contacts[0].spec.extent[0], -2.0 - s, 1e-15);  // foot2 at x = s
  EXPECT_NEAR(contacts[0].spec.extent[1], 1.0 - s, 1e-15);
  EXPECT_EQ(contacts[4].spec.surface, "leg3");  // legs_pos: foot2 against leg3
}

TEST(ScenarioFileErrors, StopConditionsAndExtents) {
  expect_error(with("  spin:\n", "  extent: [1, -1]\n  spin:\n"),
               "base.extent = [1.000000, -1.000000]: [x_min, x_max] with x_min < x_max");
  expect_error(with("  spin:\n", "  extent: [-0.5, 0.5]\n  spin:\n"),
               "contact foot2 is at x = 0.707107, off the platform");
  const std::string sim = "simulation: {end_time: 1, output_interval: 0.1}";
  expect_error(with(sim, "simulation: {end_time: 1, stop_when: [{column: com_y}]}"),
               "simulation.stop_when[0].below = missing: a stop condition needs `below`, `above`");
  expect_error(kCase1,
               "model.body_contacts.grip = '1': unknown key (expected one of: friction, "
               "limb_friction)",
               {"model.body_contacts.grip=1"});
  expect_error(kCase1, "simulation.stop_when has no element [0] (it is not a list in the file",
               {"simulation.stop_when[0].column=com_y"});
  const ScenarioFile f = parse_scenario(
      with(sim, "simulation: {end_time: 1, stop_when: [{column: com_z, below: 0}]}"), "case.yaml");
  EXPECT_THAT([&] { run(f.scenario); },
              ThrowsMessage<InputError>(
                  HasSubstr("simulation.stop_when[0].column = com_z: not a column of this run")));
}

}  // namespace
}  // namespace sepdyn

#include <sstream>

#include "sepdyn/io/csv.hpp"
#include "sepdyn/io/report.hpp"

namespace sepdyn {
namespace {

// what yaml-cpp lets through and a scenario cannot mean, and what `run` used to find only at
// t = 0 (exit 3 or 4 after `check` had passed): each is an input error while loading
TEST(ScenarioFileErrors, CaughtWhileLoadingNotWhileRunning) {
  expect_error(std::string(kCase1) + "name: again\n",
               "case.yaml:15: name is given twice (first on line 1)");
  expect_error(std::string("[a]: 1\n") + kCase1, "case.yaml:1: a map key must be a plain name");
  expect_error(std::string(kCase1) + "---\nname: b\n", "a second YAML document (after ---)");
  expect_error(with("name: t", "name: \"\xff\""), "case.yaml:1: text that is not valid UTF-8");
  expect_error(kCase1, "initial.q.th1 = nan: must be finite", {"initial.q.th1=nan"});
  expect_error(kCase1, "initial.q.th1 = inf: must be finite", {"initial.q.th1=1/0"});
  expect_error(kCase1, "the dynamics at the start are not finite",
               {"base.spin.profile={type: sine, of: rate, amplitude: 1, frequency: 1e308}"});
  // a point mass free to turn: its angle moves nothing
  expect_error(R"(name: t
model:
  bodies: [{name: b, mass: 1}]
  joints: [{type: floating, child: b, coordinates: [x, y, a]}]
)",
               "coordinate a moves no mass or inertia");
}

TEST(ScenarioFileErrors, NamesThatWouldBreakTheOutputs) {
  constexpr char kBody[] = R"(name: t
model:
  bodies: [{name: b, mass: 1, inertia: 1}]
  joints: [{type: floating, child: b, coordinates: [X, Y, A]}]
simulation: {end_time: 0.1}
)";
  std::string text = kBody;
  text.replace(text.find("[X,"), 3, "[time,");
  // found while loading (so `sepdyn check` finds it), not when the run starts
  EXPECT_THAT([&] { parse_scenario(text, "case.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("name 'time': two recorded columns")));
  // a comma or a quote in a name is quoted in the CSV header (RFC 4180)
  text = kBody;
  text.replace(text.find("[X,"), 3, "[\"x,1\",");
  text.replace(text.find(" Y,"), 3, " 'y\"q',");
  const ScenarioFile odd = parse_scenario(text, "case.yaml");
  std::ostringstream csv;
  write_csv(run(odd.scenario).trajectory, csv);
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')).substr(0, 20), "time,\"x,1\",\"y\"\"q\",A,");
  // a scenario's name is text in the report, not markup
  const std::string page = render_report(nlohmann::json::object(), "</title><script>x</script>");
  EXPECT_NE(page.find("&lt;/title&gt;&lt;script&gt;x&lt;/script&gt;"), std::string::npos);
  EXPECT_EQ(page.find("<script>x</script>"), std::string::npos);
  // and text in its data cannot close the page's script
  const std::string data_page = render_report({{"note", "</script><b>"}}, "t");
  EXPECT_NE(data_page.find(R"("note":"<\/script><b>")"), std::string::npos);
  EXPECT_EQ(data_page.find("</script><b>"), std::string::npos);
}

}  // namespace
}  // namespace sepdyn

namespace sepdyn {
namespace {

// a table file's size limit (64 MB) guards against a wrong path; `max_file_mb` lifts or lowers it
TEST(ScenarioFileErrors, ATableFilesSizeLimitIsTheScenarios) {
  const auto dir = std::filesystem::temp_directory_path() / "sepdyn_table_limit_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "spin.csv") << "0,0\n1,1\n2,4\n";
  const std::string base = std::string(kCase1);
  const auto with_table = [&](const std::string& extra) {
    std::string text = base;
    const std::string from = "profile: {type: constant_rate, rate: 1.0}";
    text.replace(text.find(from), from.size(),
                 "profile: {type: table, file: spin.csv" + extra + "}");
    return text;
  };
  const std::string source = (dir / "case.yaml").string();
  EXPECT_NO_THROW(parse_scenario(with_table(""), source));
  EXPECT_THAT([&] { parse_scenario(with_table(", max_file_mb: 0.000005"), source); },
              ThrowsMessage<InputError>(HasSubstr("more than the limit of 5")));
  EXPECT_THAT([&] { parse_scenario(with_table(", max_file_mb: 0"), source); },
              ThrowsMessage<InputError>(HasSubstr("max_file_mb = 0: must be in (0, 1e6] (MB)")));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sepdyn
