#include "sepdyn/study/reduction.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

ReductionStudy compare_reduction(const std::string& path,
                                 const std::vector<std::string>& overrides,
                                 const ReductionGrid& grid,
                                 const ProgressFn& progress) {
  for (double i : grid.inertias)
    check_input(std::isfinite(i) && i > 0.0, "--inertias", i, "must be > 0");
  for (double g : grid.gains) check_input(std::isfinite(g) && g > 0.0, "--gains", g, "must be > 0");
  ReductionStudy study;
  study.source = path;
  const ScenarioSpec spec = load_scenario_spec(path, overrides);
  const ScenarioFile reference = build_scenario(spec);
  const Model& model = reference.scenario.system->model();
  for (const BaseCoordinate& b : model.base_coordinates()) {
    if (b.spec.mode != BaseMode::Prescribed || !model.coordinates()[b.index].is_base) continue;
    study.base_coordinates.push_back(b.name);
  }
  check_input(!study.base_coordinates.empty(), "base", "no prescribed coordinate",
              "the reduction study needs a base coordinate with mode: prescribed");
  const SimulationResult prescribed = run(reference.scenario);
  if (!prescribed.completed) {
    throw InputError("the prescribed run of '" + path + "' failed: " + prescribed.error);
  }
  study.prescribed_wall_time = prescribed.wall_time;
  study.prescribed_rhs_evaluations = prescribed.stats.rhs_evaluations;
  const Trajectory& ref = prescribed.trajectory;
  std::vector<std::string> angles, forces;
  for (int k = 0; k < model.num_body_coordinates(); ++k) {
    if (model.coordinates()[k].is_angle) angles.push_back(model.coordinates()[k].name);
  }
  for (const Contact& c : reference.scenario.system->contacts()) {
    forces.push_back(c.spec.name + ".shear");
    forces.push_back(c.spec.name + ".normal");
  }
  const std::size_t total = grid.inertias.size() * grid.gains.size();
  std::size_t done = 0;
  for (double gain : grid.gains) {
    for (double inertia : grid.inertias) {
      ScenarioSpec with_servo = spec;
      for (BaseCoordinateSpec& b : with_servo.base) {
        if (b.mode != BaseMode::Prescribed) continue;
        b.mode = BaseMode::Dynamic;
        b.inertia = inertia;
        b.servo = {.gain = gain, .kp = 1.0, .ki = 0.0, .kd = 2.0 * std::sqrt(inertia / gain)};
      }
      // the dynamic platform is stiff: BDF
      with_servo.simulation.integrator.kind = IntegratorKind::CvodeBdf;
      const ScenarioFile dynamic = build_scenario(std::move(with_servo));
      const SimulationResult r = run(dynamic.scenario);
      ReductionRow row;
      row.inertia = inertia;
      row.gain = gain;
      row.completed = r.completed;
      row.error = r.error;
      row.wall_time = r.wall_time;
      row.rhs_evaluations = r.stats.rhs_evaluations;
      const Trajectory& tr = r.trajectory;
      const std::size_t rows = std::min(tr.num_rows(), ref.num_rows());
      auto max_diff = [&](const std::string& column) {
        double e = 0.0;
        for (std::size_t i = 0; i < rows; ++i)
          e = std::max(e, std::abs(tr.at(i, column) - ref.at(i, column)));
        return rows == ref.num_rows() ? e : INFINITY;
      };
      for (const auto& a : angles) {
        row.errors.emplace_back(a, max_diff(a));
        row.max_angle_error = std::max(row.max_angle_error, row.errors.back().second);
      }
      for (const auto& f : forces) {
        row.errors.emplace_back(f, max_diff(f));
        row.max_force_error = std::max(row.max_force_error, row.errors.back().second);
      }
      // the prescribed run's base coordinates are the profiles themselves
      for (const auto& b : study.base_coordinates) {
        row.tracking_error = std::max(row.tracking_error, max_diff(b));
      }
      study.rows.push_back(row);
      if (progress) progress(static_cast<double>(++done), static_cast<double>(total));
    }
  }
  return study;
}

void write_reduction_csv(const ReductionStudy& study, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError("output file '" + path + "': cannot be opened for writing");
  out.precision(10);
  out << "inertia_kgm2,gain_Nm_per_rad,completed,max_err_angle_rad,max_err_force_N,tracking_err,"
         "wall_time_s,rhs_evaluations";
  if (!study.rows.empty()) {
    for (const auto& [name, value] : study.rows.front().errors) {
      const bool force = name.find('.') != std::string::npos;
      out << ",max_err_" << name << (force ? "_N" : "_rad");
    }
  }
  out << '\n';
  for (const auto& r : study.rows) {
    out << r.inertia << ',' << r.gain << ',' << (r.completed ? 1 : 0) << ',' << r.max_angle_error
        << ',' << r.max_force_error << ',' << r.tracking_error << ',' << r.wall_time << ','
        << r.rhs_evaluations;
    for (const auto& [name, value] : r.errors) out << ',' << value;
    out << '\n';
  }
}

nlohmann::json reduction_json(const ReductionStudy& study) {
  nlohmann::json j;
  j["source"] = study.source;
  j["base_coordinates"] = study.base_coordinates;
  j["servo"] = "nu_2 = gain (e + kd de/dt), kd = 2 sqrt(inertia / gain)";
  j["prescribed"] = {{"wall_time_s", study.prescribed_wall_time},
                     {"rhs_evaluations", study.prescribed_rhs_evaluations}};
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : study.rows) {
    nlohmann::json errors;
    for (const auto& [name, value] : r.errors)
      errors[name] = std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
    rows.push_back({{"inertia", r.inertia},
                    {"gain", r.gain},
                    {"completed", r.completed},
                    {"error", r.error},
                    {"max_err_angle_rad", r.max_angle_error},
                    {"max_err_force_N", r.max_force_error},
                    {"tracking_err", r.tracking_error},
                    {"wall_time_s", r.wall_time},
                    {"rhs_evaluations", r.rhs_evaluations},
                    {"max_err", errors}});
  }
  j["rows"] = rows;
  return j;
}

}  // namespace sepdyn
