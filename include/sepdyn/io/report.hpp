#pragma once
/// \file
/// report.html: one self-contained page (opens offline) with the paper's figures as interactive
/// plots (uPlot, bundled at build time): joint angles, support forces, input torques against
/// time; an animation of the body on the platform with force arrows at the contacts and a time
/// slider; and a summary table.

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {

/// The signals of the page's three figures, by group: "angles" (the body's angle coordinates),
/// "forces" (each contact's shear and normal force) and "torques" (the actuators). summary.json
/// records them too, so that an overlay of runs (overlay_report.hpp) draws the same figures.
nlohmann::json plot_groups(const System& system);

/// The page's data but its columns and animation: the summary table, the plot groups, the
/// events, and `plotted_samples` (see columns_text).
nlohmann::json make_report_data(const ScenarioFile& file,
                                const SimulationResult& result,
                                const nlohmann::json& summary);

/// Rows the page plots at most; a longer run is plotted at every k-th sample (and its last),
/// and timeseries.csv keeps them all.
constexpr std::size_t kMaxPlottedRows = 20000;

/// The run's columns as the text of a JSON object, written directly (no JSON values built), at
/// most kMaxPlottedRows rows. Each column is {"min": a, "max": b, "q": base64 of little-endian
/// 16-bit levels k, the value a + (b - a) k / 65534, 65535 for a non-finite one}: 1.5e-5 of its
/// span, far below a pixel; or, when every value is the same float, {"constant": value or
/// null, "rows": count}. The page decodes them; timeseries.csv keeps every value exactly.
std::string columns_text(const Trajectory& trajectory);

/// Writes the whole page to `out`; `columns` is columns_text's (or "{}"), `animation`
/// animation_text's (report_animation.hpp), or "null" for a page without one (an overlay of
/// runs).
void write_report_page(std::ostream& out,
                       const nlohmann::json& data,
                       const std::string& title,
                       const std::string& columns = "{}",
                       const std::string& animation = "null");

/// The whole page as text (write_report_page's).
std::string render_report(const nlohmann::json& data,
                          const std::string& title,
                          const std::string& columns = "{}",
                          const std::string& animation = "null");

/// Writes report.html; throws InputError if it cannot be written.
/// `extra` is merged into the page's data (e.g. "compare": a reduction study, drawn on log axes).
void write_report(const ScenarioFile& file,
                  const SimulationResult& result,
                  const nlohmann::json& summary,
                  const std::string& path,
                  const nlohmann::json& extra = nlohmann::json::object());

}  // namespace sepdyn
