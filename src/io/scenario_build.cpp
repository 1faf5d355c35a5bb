// Building a scenario from its spec: the model, the controllers, the system and the initial
// state, with the checks only the built model can make (a name in the model, a start consistent
// with the contacts), each located at its field.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "sepdyn/common/error.hpp"
#include "sepdyn/control/ankle.hpp"
#include "sepdyn/control/sensory.hpp"
#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/model/paper_biped.hpp"
#include "sepdyn/sim/initial_state.hpp"
#include "sepdyn/sim/mode_switching.hpp"
#include "sepdyn/sim/paper_cases.hpp"

namespace sepdyn {
namespace {

// runs f; an InputError it throws is prefixed by `where` ("file:line")
template <typename F>
auto located(const std::string& where, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    if (where.empty()) throw;
    throw InputError(where + ": " + e.what());
  }
}

int coordinate(const Model& model, const NamedField& f) {
  return located(f.source.where, [&] { return model.coordinate_index(f.name, f.source.path); });
}
int actuator(const Model& model, const NamedField& f) {
  return located(f.source.where, [&] { return model.actuator_index(f.name, f.source.path); });
}

Model build_model(const ScenarioSpec& spec) {
  ModelBuilder b = spec.model;
  if (spec.floating) located(spec.floating_where, [&] { add_float(b, *spec.floating); });
  for (const BaseCoordinateSpec& c : spec.base) b.add_base_coordinate(c);
  return located(spec.model_where, [&] { return b.build(); });
}

// a sense's signal by its timeseries column: a contact's `.normal` or `.shear`, or a foot's
// `.cop` (a body on two or more base contacts, which the system checks)
SolvedSignal solved_signal(const NamedField& f,
                           const Model& model,
                           const std::vector<ContactSpec>& contacts) {
  const std::string& name = f.name;
  const auto dot = name.rfind('.');
  const std::string head = dot == std::string::npos ? name : name.substr(0, dot);
  const std::string tail = dot == std::string::npos ? "" : name.substr(dot + 1);
  if (tail == "normal" || tail == "shear") {
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i].name == head) {
        return {tail == "normal" ? SolvedSignal::Kind::Normal : SolvedSignal::Kind::Shear,
                static_cast<int>(i)};
      }
    }
  } else if (tail == "cop") {
    return {SolvedSignal::Kind::CentreOfPressure,
            located(f.source.where, [&] { return model.body_index(head, f.source.path); })};
  }
  std::string known;
  for (const ContactSpec& c : contacts)
    known += (known.empty() ? "" : ", ") + c.name + ".normal, " + c.name + ".shear";
  f.source.fail("'" + name + "'", "expected a contact's force (" + known +
                                      ") or a foot's centre of pressure "
                                      "(BODY.cop)");
}

std::unique_ptr<Controller> build_controller(const ControllerSpec& c,
                                             const Model& model,
                                             const SimulationOptions& run,
                                             const std::vector<ContactSpec>& contacts) {
  using Type = ControllerSpec::Type;
  switch (c.type) {
    case Type::None:
      return std::make_unique<ZeroController>();
    case Type::HipPd:
      return located(c.where, [&] {
        const std::string prefix = c.subsystem.name.empty() ? "" : c.subsystem.name + "/";
        return paper_hip_pd(model, c.kp, c.kd, prefix);
      });
    case Type::AnklePd:
      return located(c.where, [&] {
        return std::make_unique<GravitoInertialAnklePd>(model, c.actuator, c.coordinate, c.kp, c.kd,
                                                        c.upright, c.gravito_inertial);
      });
    case Type::Sensory:
      return located(c.where, [&] {
        return std::make_unique<SensoryFeedback>(model, c.sensory, run.start_time, run.end_time);
      });
    case Type::Coactivation:
    case Type::Linear:
      break;
  }
  const int n = model.num_coordinates(), nu = model.num_actuators();
  Eigen::MatrixXd Kp = Eigen::MatrixXd::Zero(nu, n), Kd = Eigen::MatrixXd::Zero(nu, n);
  Eigen::VectorXd reference = Eigen::VectorXd::Zero(n), offset = Eigen::VectorXd::Zero(nu);
  for (const NamedValue& r : c.reference) reference[coordinate(model, r.name)] = r.value;
  if (c.type == Type::Coactivation) {
    for (std::size_t a = 0; a < c.actuators.size(); ++a) {
      const int ia = actuator(model, {c.actuators[a], c.actuators_source});
      for (const std::string& name : c.coordinates) {
        const int k = coordinate(model, {name, c.coordinates_source});
        const double E = model.actuator_map()(k, ia);
        Kp(ia, k) = c.K[a] * E;
        Kd(ia, k) = c.L[a] * E;
      }
    }
  } else {
    for (const GainSpec& g : c.gains) {
      const int ia = actuator(model, g.actuator), k = coordinate(model, g.coordinate);
      Kp(ia, k) += g.kp;
      Kd(ia, k) += g.kd;
    }
    for (const NamedValue& o : c.offset) offset[actuator(model, o.name)] = o.value;
  }
  auto feedback = located(c.where, [&] {
    return std::make_unique<LinearFeedback>(model, Kp, Kd, reference, offset, c.delay);
  });
  for (const auto& [name, profile] : c.planned) feedback->plan(coordinate(model, name), profile);
  for (const SenseSpec& s : c.senses) {
    LinearFeedback::Sense sense;
    sense.actuator = actuator(model, s.actuator);
    sense.signal = solved_signal(s.signal, model, contacts);
    sense.name = s.signal.name;
    sense.unit = sense.signal.kind == SolvedSignal::Kind::CentreOfPressure ? "m" : "N";
    sense.gain = s.gain;
    sense.reference = s.reference;
    sense.time_constant = s.time_constant;
    located(s.where, [&] { feedback->add_sense(sense, s.path); });
  }
  return feedback;
}

std::unique_ptr<Controller> build_controllers(const ScenarioSpec& spec, const Model& model) {
  if (spec.controllers.empty()) return std::make_unique<ZeroController>();
  if (spec.controllers.size() == 1)
    return build_controller(spec.controllers.front(), model, spec.simulation, spec.contacts);
  std::vector<std::unique_ptr<Controller>> parts;
  for (const ControllerSpec& c : spec.controllers)
    parts.push_back(build_controller(c, model, spec.simulation, spec.contacts));
  return std::make_unique<SumController>(std::move(parts));
}

// initial.q and initial.qd: only a body coordinate that is free (or on a spring) takes one
void set_initial_values(const std::vector<NamedValue>& values,
                        const Model& model,
                        Eigen::VectorXd& out) {
  for (const NamedValue& v : values) {
    const int k = coordinate(model, v.name);
    const Coordinate& c = model.coordinates()[k];
    if (c.is_base) {
      v.name.source.fail("given", "a base coordinate starts on its profile; change base." +
                                      std::string(c.name == "beta" ? "spin" : c.name) +
                                      ".profile instead");
    }
    // a dynamic drive without a servo is a spring and damper: its profile only starts it
    const bool spring = c.base >= 0 && [&] {
      const BaseCoordinateSpec& d = model.base_coordinates()[c.base].spec;
      return d.mode == BaseMode::Dynamic && d.servo.gain == 0.0;
    }();
    if (c.base >= 0 && !spring) {
      v.name.source.fail("given",
                         "a driven coordinate starts on its profile; change its drive's profile "
                         "instead");
    }
    out[k] = v.value;
  }
}

// What `run` would reject at its first evaluation, found while loading (so that `check` finds
// it too): non-finite values, a coordinate that moves no mass, contacts whose rows are
// singular, starting modes of which no combination is consistent.
void check_initial_evaluation(const Scenario& s, const std::string& where) {
  const System& system = *s.system;
  const Eigen::VectorXd x = s.initial_state();
  for (int i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      const int nd = static_cast<int>(system.dynamic_coordinates().size());
      const std::string what = i < 2 * nd ? system.model()
                                                    .coordinates()[static_cast<std::size_t>(
                                                        system.dynamic_coordinates()[i % nd])]
                                                    .name +
                                                (i < nd ? "" : "d")
                                          : "a servo integral";
      throw InputError(where + ": initial." + (i < nd ? "q." : "qd.") + what + " = " +
                       std::to_string(x[i]) + ": must be finite");
    }
  }
  Workspace ws = system.make_workspace();
  Eigen::VectorXd xdot(x.size());
  const double t0 = s.simulation.start_time;
  if (!system.derivative(t0, x.data(), xdot.data(), ws)) {
    const Model& model = system.model();
    if (ws.status == SolveStatus::MassMatrixNotPositiveDefinite) {
      const MatrixN& M = mass_matrix(model, ws.data);
      std::string names;
      for (const int k : system.dynamic_coordinates()) {
        if (!(M(k, k) > 0.0)) names += (names.empty() ? "" : ", ") + model.coordinates()[k].name;
      }
      throw InputError(where + ": the mass matrix at the start is singular: " +
                       (names.empty() ? std::string("its coordinates move no independent mass")
                                      : "coordinate " + names + " moves no mass or inertia") +
                       " (give the bodies mass, inertia, or fix the coordinate)");
    }
    if (ws.status == SolveStatus::ConstraintsSingular) {
      throw InputError(where +
                       ": the contacts' constraint rows are singular at the start (a "
                       "sliding contact with no consistent normal force, or contacts "
                       "that fix nothing)");
    }
    throw InputError(where +
                     ": the dynamics at the start are not finite (a profile, a "
                     "parameter or an initial value too large?)");
  }
  Eigen::VectorXd probe = x;
  try {
    resolve_initial_modes(system, ws, t0, probe);  // throws when no modes are consistent
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

}  // namespace

std::shared_ptr<const System> build_system(const ScenarioSpec& spec) {
  Model model = build_model(spec);
  auto controller = build_controllers(spec, model);
  return located(spec.contacts_where, [&] {
    return std::make_shared<const System>(std::move(model), spec.contacts, std::move(controller),
                                          spec.system);
  });
}

namespace {

// the start on a built system; `columns`: check the names of its time series (once a system)
ScenarioFile start_scenario(ScenarioSpec spec, std::shared_ptr<const System> system, bool columns) {
  SEPDYN_DEMAND(system != nullptr);
  ScenarioFile out;
  Scenario& s = out.scenario;
  s.name = spec.name;
  s.description = spec.description;
  s.simulation = spec.simulation;
  s.system = std::move(system);
  const Model& model = s.system->model();

  // initial state: base coordinates from their profiles, body coordinates from the spec
  const int n = model.num_coordinates();
  s.q0 = Eigen::VectorXd::Zero(n);
  s.qd0 = Eigen::VectorXd::Zero(n);
  apply_base_profiles(model, s.simulation.start_time, s.q0, s.qd0);
  set_initial_values(spec.initial.q, model, s.q0);
  set_initial_values(spec.initial.qd, model, s.qd0);
  // delayed feedback: the past before the start, per body coordinate (docs/senses.md)
  if (!spec.initial.history.empty() && s.system->controller().delays().empty()) {
    spec.initial.history_source.fail(
        "given", "the controller reads no delayed signal, so the run has no past to give");
  }
  for (const auto& [name, profile] : spec.initial.history) {
    const int k = coordinate(model, name);
    const Coordinate& c = model.coordinates()[k];
    if (c.is_base || c.base >= 0) {
      name.source.fail("given",
                       "a base or driven coordinate's past is not integrated; give the past of a "
                       "body coordinate");
    }
    s.simulation.initial_history.push_back({k, profile});
  }
  if (spec.initial.project) {
    project_onto_constraints(*s.system, s.q0, s.qd0);
  } else {
    const ConstraintResidual r = constraint_residual(*s.system, s.q0, s.qd0);
    if (r.position > spec.initial.tolerance || r.velocity > spec.initial.tolerance) {
      std::ostringstream msg;
      msg << spec.initial_where << ": initial = the state given: violates the contacts by "
          << r.position << " m / " << r.velocity << " m/s (tolerance " << spec.initial.tolerance
          << "; " << r.detail
          << "); correct initial.q and initial.qd, or set initial.project: true";
      throw InputError(msg.str());
    }
  }
  check_initial_evaluation(s, spec.initial_where);
  {
    // the sample limit depends on `--allow-large`: run and check apply it themselves
    SimulationOptions unlimited = s.simulation;
    unlimited.max_samples = 0.0;
    located(spec.simulation_where,
            [&] { check_simulation_options(*s.system, unlimited, columns); });
  }
  out.resolved = std::move(spec.resolved);
  for (int k = 0; k < n; ++k) {
    out.resolved["initial"]["q"][s.system->model().coordinates()[k].name] = s.q0[k];
    out.resolved["initial"]["qd"][s.system->model().coordinates()[k].name] = s.qd0[k];
  }
  out.outputs = spec.outputs;
  out.source = std::move(spec.source);
  out.disturbance_period = spec.disturbance_period;
  out.warnings = std::move(spec.warnings);
  return out;
}

}  // namespace

ScenarioFile build_scenario(ScenarioSpec spec) {
  std::shared_ptr<const System> system = build_system(spec);
  return start_scenario(std::move(spec), std::move(system), true);
}

ScenarioFile build_scenario(ScenarioSpec spec, std::shared_ptr<const System> system) {
  // a kept system's columns were checked when it was built (and every run checks them again)
  return start_scenario(std::move(spec), std::move(system), false);
}

ScenarioSpec with_linear_feedback(ScenarioSpec spec,
                                  const Model& model,
                                  const Eigen::MatrixXd& kp,
                                  const Eigen::MatrixXd& kd,
                                  const Eigen::VectorXd& reference) {
  ControllerSpec c;
  c.type = ControllerSpec::Type::Linear;
  c.where = spec.source;
  const FieldSource designed{spec.source, "controller (the designed feedback)"};
  for (int a = 0; a < model.num_actuators(); ++a) {
    for (int k = 0; k < model.num_coordinates(); ++k) {
      if (kp(a, k) == 0.0 && kd(a, k) == 0.0) continue;
      c.gains.push_back({{model.actuators()[a].name, designed},
                         {model.coordinates()[k].name, designed},
                         kp(a, k),
                         kd(a, k)});
    }
  }
  std::vector<NamedValue> start;
  for (int k = 0; k < model.num_body_coordinates(); ++k) {
    const NamedField name{model.coordinates()[k].name, designed};
    c.reference.push_back({name, reference[k]});
    start.push_back({name, reference[k]});
  }
  // the designed feedback is local: the run starts at the equilibrium it was designed about
  std::erase_if(spec.initial.q, [&](const NamedValue& v) {
    return std::any_of(start.begin(), start.end(),
                       [&](const NamedValue& s) { return s.name.name == v.name.name; });
  });
  spec.initial.q.insert(spec.initial.q.end(), start.begin(), start.end());
  spec.controllers.push_back(std::move(c));
  return spec;
}

}  // namespace sepdyn
