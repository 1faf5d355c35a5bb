#include "sepdyn/io/analysis_json.hpp"

#include "sepdyn/common/json_number.hpp"

namespace sepdyn {
namespace {

nlohmann::json vector_json(const Eigen::VectorXd& v) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(number_or_null(v[i]));
  return j;
}

}  // namespace

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json j = nlohmann::json::array();
  // element by element: a row of a matrix with no columns (B without actuators) is a block of
  // null data, which Eigen offsets
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(number_or_null(m(r, c)));
    j.push_back(std::move(row));
  }
  return j;
}

nlohmann::json analysis_json(const Scenario& scenario,
                             const Equilibrium& eq,
                             const Linearization& lin,
                             const Stability& st) {
  const System& system = *scenario.system;
  const Model& model = system.model();
  nlohmann::json j;
  nlohmann::json q = nlohmann::json::object();
  for (int k = 0; k < model.num_coordinates(); ++k) q[model.coordinates()[k].name] = eq.q[k];
  j["equilibrium"]["q"] = q;
  j["equilibrium"]["residual"] = eq.residual;
  nlohmann::json forces = nlohmann::json::object(), u = nlohmann::json::object();
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    forces[system.contacts()[c].spec.name] = {{"shear_N", eq.contact_force[c][0]},
                                              {"normal_N", eq.contact_force[c][1]}};
  }
  for (int a = 0; a < model.num_actuators(); ++a) u[model.actuators()[a].name] = eq.u[a];
  j["equilibrium"]["contact_forces"] = forces;
  j["equilibrium"]["centre_of_pressure_m"] = number_or_null(eq.centre_of_pressure);
  j["equilibrium"]["actuators_Nm"] = u;
  // the controller's own states (its filters), by their timeseries columns
  nlohmann::json w = nlohmann::json::object();
  const auto columns = system.controller().state_columns();
  for (std::size_t i = 0; i < columns.size(); ++i)
    w[columns[i].first] = eq.controller_states[static_cast<Eigen::Index>(i)];
  j["equilibrium"]["controller_states"] = w;
  j["minimal_coordinates"] = lin.tangent.cols();
  nlohmann::json tangent = nlohmann::json::object();
  const auto& dyn = system.dynamic_coordinates();
  for (std::size_t i = 0; i < dyn.size(); ++i) {
    tangent[model.coordinates()[dyn[i]].name] =
        vector_json(lin.tangent.row(static_cast<Eigen::Index>(i)).transpose());
  }
  j["linearization"]["tangent"] = tangent;
  j["linearization"]["state"] = "z = [xi, xid], xi = N' (q - q*) over the dynamic coordinates";
  j["linearization"]["A"] = matrix_json(lin.A);
  j["linearization"]["B"] = matrix_json(lin.B);
  nlohmann::json inputs = nlohmann::json::array();
  for (const auto& a : model.actuators()) inputs.push_back(a.name);
  j["linearization"]["inputs"] = inputs;
  j["linearization"]["outputs"] = lin.outputs;
  j["linearization"]["output_values"] = vector_json(lin.output_values);
  j["linearization"]["C"] = matrix_json(lin.C);
  j["linearization"]["D"] = matrix_json(lin.D);
  nlohmann::json eig = nlohmann::json::array();
  for (Eigen::Index i = 0; i < lin.eigenvalues.size(); ++i) {
    eig.push_back(
        {{"real", lin.eigenvalues[i].real()},
         {"imag", lin.eigenvalues[i].imag()},
         {"damping_ratio", st.damping_ratios[static_cast<std::size_t>(i)]},
         {"natural_frequency_rad_s", st.natural_frequencies[static_cast<std::size_t>(i)]}});
  }
  j["eigenvalues"] = eig;
  j["stable"] = st.stable;
  j["verdict"] = verdict(st);
  j["neutral_modes"] = st.neutral;
  j["largest_real_part"] = st.largest_real_part;
  j["stability_margin_1_s"] = -st.largest_real_part;
  j["predicted_settling_time_s"] = number_or_null(st.settling_time);
  j["settling_definition"] = "ln(50) / (slowest decay rate): 2 % of the slowest mode's envelope";
  return j;
}

nlohmann::json floquet_json(const Floquet& f) {
  nlohmann::json mu = nlohmann::json::array();
  for (Eigen::Index i = 0; i < f.multipliers.size(); ++i) {
    mu.push_back({{"real", f.multipliers[i].real()},
                  {"imag", f.multipliers[i].imag()},
                  {"modulus", std::abs(f.multipliers[i])}});
  }
  return {
      {"period_s", f.period}, {"floquet_multipliers", mu}, {"monodromy", matrix_json(f.monodromy)},
      {"stable", f.stable},   {"verdict", verdict(f)},     {"neutral_multipliers", f.neutral}};
}

nlohmann::json lyapunov_json(const LyapunovEstimate& e) {
  return {{"definition",
           "{z' P z <= level}: A'P + PA = -Q; the largest level set where Vdot < 0 and the "
           "contact mode holds"},
          {"P", matrix_json(e.P)},
          {"Q", matrix_json(e.Q)},
          {"level", number_or_null(e.level)},
          {"limited_by", e.limited_by},
          {"limiting_point", vector_json(e.limiting_point)},
          {"rays", e.rays},
          {"samples_checked", e.samples},
          {"sample_violations", e.sample_violations},
          {"extent", vector_json(e.extent)}};
}

nlohmann::json basin_json(const BasinMap& map, const std::vector<std::array<double, 2>>& trace) {
  auto axis = [](const BasinAxis& a) {
    return nlohmann::json{
        {"label", a.label}, {"unit", a.unit}, {"min", a.min}, {"max", a.max}, {"count", a.count}};
  };
  nlohmann::json cells = nlohmann::json::array();
  std::map<std::string, int> counts;
  for (const auto& c : map.cells) {
    cells.push_back({{"x", c.x},
                     {"y", c.y},
                     {"outcome", to_string(c.outcome)},
                     {"time_s", c.time},
                     {"level", number_or_null(c.level)},
                     {"final_norm", c.final_norm}});
    if (!c.error.empty()) cells.back()["error"] = c.error;
    ++counts[to_string(c.outcome)];
  }
  nlohmann::json t = nlohmann::json::array();
  for (const auto& p : trace) t.push_back({p[0], p[1]});
  return {{"x", axis(map.x)},
          {"y", axis(map.y)},
          {"horizon_s", map.horizon},
          {"tolerance", map.tolerance},
          {"fall_criterion", "a contact lifts off (or a bilateral contact's normal force < 0)"},
          {"counts", counts},
          {"cells", cells},
          {"lyapunov_trace", t},
          {"wall_time_s", map.wall_time}};
}

nlohmann::json stability_along_json(const StabilityAlong& along) {
  nlohmann::json j;
  j["path"] = along.axis.path;
  j["values"] = along.values;
  nlohmann::json re = nlohmann::json::array(), im = nlohmann::json::array(),
                 lead = nlohmann::json::array(), failures = nlohmann::json::array();
  for (std::size_t i = 0; i < along.values.size(); ++i) {
    nlohmann::json r = nlohmann::json::array(), m = nlohmann::json::array();
    for (Eigen::Index k = 0; k < along.eigenvalues[i].size(); ++k) {
      r.push_back(along.eigenvalues[i][k].real());
      m.push_back(along.eigenvalues[i][k].imag());
    }
    re.push_back(r);
    im.push_back(m);
    lead.push_back(std::isfinite(along.leading_real_part[i])
                       ? nlohmann::json(along.leading_real_part[i])
                       : nlohmann::json());
    failures.push_back(along.failures[i]);
  }
  j["eigenvalues_real"] = re;
  j["eigenvalues_imag"] = im;
  j["leading_real_part"] = lead;
  j["no_equilibrium"] = failures;
  nlohmann::json crossings = nlohmann::json::array();
  for (const StabilityCrossing& c : along.crossings) {
    crossings.push_back({{"value", c.value},
                         {"kind", c.kind},
                         {"frequency_rad_s", c.frequency},
                         {"direction", c.stabilising ? "stabilising" : "destabilising"}});
  }
  j["crossings"] = crossings;
  return j;
}

nlohmann::json stability_chart_json(const StabilityChart& chart) {
  auto axis = [](const ParameterAxis& a) {
    return nlohmann::json{{"label", a.path}, {"min", a.from}, {"max", a.to}, {"count", a.count}};
  };
  nlohmann::json cells = nlohmann::json::array();
  for (const ChartCell& c : chart.cells) {
    nlohmann::json j{{"x", c.x}, {"y", c.y}};
    if (c.ok) {
      j["rightmost_real"] = c.rightmost.real();
      j["rightmost_imag"] = std::abs(c.rightmost.imag());
      j["stable"] = c.rightmost.real() < 0.0;
    } else {
      j["stable"] = nullptr;
      j["failure"] = c.failure;
    }
    cells.push_back(std::move(j));
  }
  return {{"x", axis(chart.x)},
          {"y", axis(chart.y)},
          {"counts",
           {{"stable", chart.stable}, {"unstable", chart.unstable}, {"failed", chart.failed}}},
          {"cells", cells}};
}

}  // namespace sepdyn
