#pragma once
/// \file
/// summary.json: the scenario as resolved, settle times, final values, ranges, contact loading
/// (minimum normal force, friction coefficient needed), wall time and solver statistics.

#include <string>

#include <nlohmann/json.hpp>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {

/// Settle time of a series, the definition of docs/paper-biped.md:
/// - constant disturbance (period <= 0): the first time after which the series stays within 2 %
///   of its total change |x(end) - x(0)| of its final value;
/// - periodic disturbance of period T: the first time after which |x(t) - x(t + kT)| stays within
///   2 % of the steady peak-to-peak (over the last period), comparing each sample with the sample
///   a whole number of periods later in the last period.
/// Returns NaN when the series does not move (total change, or peak-to-peak, below 1e-9) or does
/// not settle within the record.
double settle_time(const std::vector<double>& time, const std::vector<double>& x, double period);

/// The summary of a run as JSON.
nlohmann::json make_summary(const ScenarioFile& file, const SimulationResult& result);

/// Writes summary.json; throws InputError if it cannot be written.
void write_summary(const nlohmann::json& summary, const std::string& path);

}  // namespace sepdyn
