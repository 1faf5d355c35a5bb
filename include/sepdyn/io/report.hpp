#pragma once
/// \file
/// report.html: one self-contained page (opens offline) with the paper's figures as interactive
/// plots (uPlot, bundled at build time): joint angles, support forces, input torques against
/// time; an animation of the body on the platform with force arrows at the contacts and a time
/// slider; and a summary table.

#include <string>

#include <nlohmann/json.hpp>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {

/// The page's data: the run's columns, the animation frames and the summary table.
nlohmann::json make_report_data(const ScenarioFile& file,
                                const SimulationResult& result,
                                const nlohmann::json& summary);

/// The whole page as text.
std::string render_report(const nlohmann::json& data, const std::string& title);

/// Writes report.html; throws InputError if it cannot be written.
/// `extra` is merged into the page's data (e.g. "compare": a reduction study, drawn on log axes).
void write_report(const ScenarioFile& file,
                  const SimulationResult& result,
                  const nlohmann::json& summary,
                  const std::string& path,
                  const nlohmann::json& extra = nlohmann::json::object());

}  // namespace sepdyn
