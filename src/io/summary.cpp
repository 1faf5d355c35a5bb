#include "sepdyn/io/summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "sepdyn/common/error.hpp"
#include "sepdyn/common/json_number.hpp"
#include "sepdyn/io/ergonomics.hpp"
#include "sepdyn/io/report.hpp"
#include "sepdyn/io/run_metrics.hpp"
#include "sepdyn/io/strategy.hpp"

namespace sepdyn {
namespace {

constexpr double kSettleBand = 0.02;
constexpr double kStill = 1e-9;

}  // namespace

double settle_time(const std::vector<double>& time, const std::vector<double>& x, double period) {
  const std::size_t n = x.size();
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> error(n);
  double band = 0.0;
  if (period <= 0.0) {
    band = kSettleBand * std::abs(x[n - 1] - x[0]);
    if (band < kSettleBand * kStill) return std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) error[i] = std::abs(x[i] - x[n - 1]);
  } else {
    const double dt = (time[n - 1] - time[0]) / static_cast<double>(n - 1);
    const auto per = static_cast<std::size_t>(std::llround(period / dt));
    if (per < 2 || per >= n) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t last_start = n - 1 - per;
    double lo = x[last_start], hi = x[last_start];
    for (std::size_t i = last_start; i < n; ++i) {
      lo = std::min(lo, x[i]);
      hi = std::max(hi, x[i]);
    }
    band = kSettleBand * (hi - lo);
    if (band < kSettleBand * kStill) return std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
      // the sample a whole number of periods later, inside the last period
      std::size_t j = i;
      while (j + per < n) j += per;
      error[i] = std::abs(x[i] - x[j]);
    }
  }
  // first time after which the error stays inside the band
  std::size_t first = n;
  for (std::size_t i = n; i-- > 0;) {
    if (error[i] > band) break;
    first = i;
  }
  if (first >= n) return std::numeric_limits<double>::quiet_NaN();
  return time[first] - time[0];
}

nlohmann::json make_summary(const ScenarioFile& file, const SimulationResult& result) {
  const Trajectory& tr = result.trajectory;
  const System& system = *file.scenario.system;
  const Model& model = system.model();
  nlohmann::json s;
  s["scenario"] = file.resolved;
  s["source"] = file.source;
  s["completed"] = result.completed;
  if (!result.stopped_by.empty()) s["stopped_by"] = result.stopped_by;
  if (result.interrupted) s["interrupted"] = true;
  if (!result.completed) {
    s["error"] = result.error;
    s["failed_at"] = result.failed_at;
  }
  s["samples"] = tr.num_rows();
  if (nlohmann::json strategy = balance_strategy(tr); !strategy.is_null()) s["strategy"] = strategy;
  nlohmann::json columns = nlohmann::json::array();
  for (std::size_t c = 0; c < tr.num_columns(); ++c) {
    columns.push_back({{"name", tr.names()[c]}, {"unit", tr.units()[c]}});
  }
  s["columns"] = columns;
  s["solver"] = {{"integrator", to_string(file.scenario.simulation.integrator.kind)},
                 {"steps", result.stats.steps},
                 {"rhs_evaluations", result.stats.rhs_evaluations},
                 {"model_evaluations", result.stats.model_evaluations},
                 {"error_test_failures", result.stats.error_test_failures},
                 {"wall_time_s", result.wall_time}};
  if (file.scenario.simulation.integrator.kind == IntegratorKind::ArkodeErk) {
    s["solver"]["erk_method"] = to_string(file.scenario.simulation.integrator.erk_method);
  }
  if (file.scenario.simulation.integrator.kind == IntegratorKind::CvodeBdf) {
    s["solver"]["jacobian"] = to_string(file.scenario.simulation.integrator.jacobian);
  }
  nlohmann::json events = nlohmann::json::array();
  for (const ContactEvent& e : result.events) {
    nlohmann::json row = {{"time", e.time},
                          {"contact", e.contact},
                          {"kind", to_string(e.kind)},
                          {"from", to_string(e.from)},
                          {"to", to_string(e.to)},
                          {"force_N", {e.force[0], e.force[1]}},
                          {"impulse_Ns", {e.impulse[0], e.impulse[1]}},
                          {"energy_lost_J", e.energy_lost}};
    // the slip direction along the surface's tangent (+1 or -1) of a sliding side
    if (e.from == ContactMode::Sliding) row["slip_from"] = e.slip_from;
    if (e.to == ContactMode::Sliding) row["slip_to"] = e.slip_to;
    // a wheel's roll (0 held, +1 or -1 turning that way) when it changed
    if (e.roll_from != e.roll_to) {
      row["roll_from"] = e.roll_from;
      row["roll_to"] = e.roll_to;
    }
    if (e.at_start) row["at_start"] = true;
    if (!e.note.empty()) row["note"] = e.note;
    events.push_back(std::move(row));
  }
  s["events"] = events;
  // the first time the body loses a contact with the base (a foot lifting, tipping or leaving the
  // surface's edge)
  s["support_lost"] = nullptr;
  for (const ContactEvent& e : result.events) {
    if (e.kind != EventKind::LiftOff && e.kind != EventKind::OffEdge) continue;
    const auto c = std::find_if(system.contacts().begin(), system.contacts().end(),
                                [&](const Contact& x) { return x.spec.name == e.contact; });
    if (c == system.contacts().end() || c->surface != 0) continue;
    s["support_lost"] = {{"time_s", e.time}, {"contact", e.contact}};
    break;
  }
  s["plots"] = plot_groups(system);
  if (tr.num_rows() == 0) return s;
  const std::size_t last = tr.num_rows() - 1;
  const std::vector<double> time = tr.series("time");
  nlohmann::json final_values, ranges;
  for (std::size_t c = 0; c < tr.num_columns(); ++c) {
    const std::string& name = tr.names()[c];
    final_values[name] = number_or_null(tr.at(last, c));
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t r = 0; r < tr.num_rows(); ++r) {
      const double v = tr.at(r, c);
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (name != "time") ranges[name] = {number_or_null(lo), number_or_null(hi)};
  }
  s["final"] = final_values;
  s["ranges"] = ranges;
  // settle times of the body's angles
  nlohmann::json settle;
  settle["definition"] =
      file.disturbance_period > 0.0
          ? "first time after which the angle stays within 2 % of its steady peak-to-peak of the "
            "periodic response (each sample against the sample whole periods later in the last "
            "period; period " +
                std::to_string(file.disturbance_period) + " s)"
          : "first time after which the angle stays within 2 % of its total change of its final "
            "value";
  for (int k = 0; k < model.num_body_coordinates(); ++k) {
    const Coordinate& c = model.coordinates()[k];
    if (!c.is_angle) continue;
    settle[c.name] = number_or_null(settle_time(time, tr.series(c.name), file.disturbance_period));
  }
  s["settle_time_s"] = settle;
  // how far each angle went from where it started (a sweep's `excursion` figure)
  nlohmann::json excursion;
  excursion["definition"] = "the largest |angle(t) - angle(0)| over the samples";
  for (int k = 0; k < model.num_body_coordinates(); ++k) {
    const Coordinate& c = model.coordinates()[k];
    if (c.is_angle) excursion[c.name] = number_or_null(largest_excursion(tr.series(c.name)));
  }
  s["max_excursion_rad"] = excursion;
  // contact loading
  nlohmann::json contacts;
  for (const Contact& c : system.contacts()) {
    const ContactLoading loading = contact_loading(tr, c.spec.name);
    const double min_normal = loading.min_normal;
    contacts[c.spec.name] = {
        {"body", model.bodies()[static_cast<std::size_t>(c.body)].name},
        {"surface", model.bodies()[static_cast<std::size_t>(c.surface)].name},
        {"support", c.surface == 0},
        {"min_normal_N", number_or_null(min_normal)},
        {"friction_needed",
         loading.stuck ? nlohmann::json(loading.friction_needed) : nlohmann::json()},
        {"friction_available", c.spec.friction_static},
        {"loses_contact", min_normal <= 0.0}};
    if (model.has_spin()) {
      // the friction the resultant of the in-plane shear and the lateral load needs
      const auto lateral = tr.series(c.spec.name + ".lateral");
      const auto shear = tr.series(c.spec.name + ".shear");
      const auto normal = tr.series(c.spec.name + ".normal");
      double mu_total = 0.0, peak_lateral = 0.0;
      for (std::size_t r = 0; r < normal.size(); ++r) {
        peak_lateral = std::max(peak_lateral, std::abs(lateral[r]));
        if (normal[r] > 0.0)
          mu_total = std::max(mu_total, std::hypot(shear[r], lateral[r]) / normal[r]);
      }
      contacts[c.spec.name]["peak_lateral_N"] = peak_lateral;
      contacts[c.spec.name]["friction_needed_total"] =
          min_normal > 0.0 ? nlohmann::json(mu_total) : nlohmann::json();
    }
  }
  s["contacts"] = contacts;
  s["contacts_definition"] =
      "friction_needed: the largest |shear| / normal while the contact is stuck (null: never "
      "stuck with a load); friction_available: its static coefficient mu_s; min_normal_N: the "
      "least normal force (0: it separates)";
  if (model.has_spin() && !system.contacts().empty()) {
    // the out-of-plane loads: their peak, and the half-width of foot that would carry their
    // moment about the radial axis
    const auto load = tr.series("lateral_load"), moment = tr.series("lateral_moment_radial");
    double peak_load = 0.0, peak_moment = 0.0, half_width = 0.0;
    for (std::size_t r = 0; r < load.size(); ++r) {
      peak_load = std::max(peak_load, std::abs(load[r]));
      peak_moment = std::max(peak_moment, std::abs(moment[r]));
      double normal = 0.0;
      for (const Contact& c : system.contacts()) {
        if (c.surface == 0) normal += std::max(0.0, tr.at(r, c.spec.name + ".normal"));
      }
      if (normal > 0.0) half_width = std::max(half_width, std::abs(moment[r]) / normal);
    }
    s["out_of_plane"] = {{"peak_lateral_load_N", peak_load},
                         {"peak_moment_radial_N_m", peak_moment},
                         {"foot_half_width_needed_m", half_width}};
  }
  // the base's drives: the peak load and the peak power each supplies
  nlohmann::json base, drives;  // the driven subsystem coordinates apart from the base's
  for (const BaseCoordinate& b : model.base_coordinates()) {
    const std::string& name = model.coordinates()[b.index].name;
    const auto load = tr.series(drive_column_prefix(model, b) + ".drive");
    const auto rate = tr.series(name + "d");
    std::vector<double> power(load.size());
    for (std::size_t r = 0; r < load.size(); ++r) power[r] = load[r] * rate[r];
    const double peak_load = peak_value(load), peak_power = peak_value(power);
    (model.coordinates()[b.index].is_base ? base : drives)[name] = {
        {"peak_drive", peak_load}, {"peak_drive_power_W", peak_power}};
  }
  if (!base.empty()) s["base"] = base;
  if (!drives.empty()) s["drives"] = drives;
  if (nlohmann::json sickness = motion_sickness_json(system, tr); !sickness.is_null())
    s["motion_sickness"] = sickness;
  if (nlohmann::json mii = motion_induced_interruptions_json(system, tr); !mii.is_null())
    s["motion_induced_interruptions"] = mii;
  // the work-energy account at the end, and the largest residual of the balance on the way
  if (system.account_offset() >= 0) {
    const double residual = largest_energy_residual(tr);
    s["energy"] = {{"work_actuators_J", tr.at(last, "work_actuators")},
                   {"work_drive_J", tr.at(last, "work_drive")},
                   {"friction_dissipation_J", tr.at(last, "friction_dissipation")},
                   {"damping_dissipation_J", tr.at(last, "damping_dissipation")},
                   {"impact_losses_J", tr.at(last, "impact_losses")},
                   {"max_abs_residual_J", residual},
                   {"definition",
                    "energy_residual = E(t) - E(0) - work_actuators - work_drive + "
                    "friction_dissipation + damping_dissipation + impact_losses"}};
  }
  return s;
}

void write_summary(const nlohmann::json& summary, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError("output file '" + path + "': cannot be opened for writing");
  out << summary.dump(2) << '\n';
}

}  // namespace sepdyn
