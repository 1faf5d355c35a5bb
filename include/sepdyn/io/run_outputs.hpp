#pragma once
/// \file
/// Writing a run's folder: timeseries.csv, summary.json, report.html.

#include <string>

#include <nlohmann/json.hpp>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {

/// Creates `directory` (and its parents) if needed; throws InputError, naming it, when it cannot
/// be made or is not a folder. The commands call it before they simulate, so that an unusable
/// -o costs no run.
void ensure_output_folder(const std::string& directory);

/// Writes the outputs the scenario asks for into `directory` (created if missing) and returns
/// the paths written. A failed run is written all the same: what was recorded is kept.
std::vector<std::string> write_outputs(
    const ScenarioFile& file,
    const SimulationResult& result,
    const std::string& directory,
    const nlohmann::json& report_extra = nlohmann::json::object());

}  // namespace sepdyn
