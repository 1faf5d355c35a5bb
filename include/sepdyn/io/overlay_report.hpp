#pragma once
/// \file
/// One report over several runs' folders (`sepdyn report DIR...`): the runs' signals overlaid on
/// shared time axes (a colour per run), and a table comparing what each run's summary says: the
/// first loss of a support contact, the least normal force, the largest excursion of each angle,
/// the balance strategy. Built from the folders' timeseries.csv and summary.json alone, so runs
/// of different scenarios, models or builds can be compared.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn {

/// A finished run's folder, as read back.
struct RunFolder {
  std::string folder;
  std::string label;  ///< the folder's own name
  nlohmann::json summary;
  Trajectory trajectory;  ///< timeseries.csv, with the units summary.json gives
};

/// Reads `folder`'s summary.json and timeseries.csv. Throws InputError naming the folder and
/// the missing or unreadable file (a run with `outputs.csv: false` has no time series to overlay).
RunFolder read_run_folder(const std::string& folder);

/// The comparison table: one row per run, as {"columns": [...], "rows": [[...], ...]} with
/// texts and numbers (null: none).
nlohmann::json overlay_table(const std::vector<RunFolder>& runs);

/// The page's data (render_report's), with every run's columns.
nlohmann::json make_overlay_data(const std::vector<RunFolder>& runs);

/// Writes the overlay page to `path`; throws InputError if it cannot be written, or for fewer
/// than one run.
void write_overlay_report(const std::vector<RunFolder>& runs, const std::string& path);

}  // namespace sepdyn
