#pragma once
/// \file
/// Writing a run's folder: timeseries.csv, summary.json, report.html.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sepdyn/io/csv.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {

/// Creates `directory` (and its parents) if needed; throws InputError, naming it, when it cannot
/// be made or is not a folder. The commands call it before they simulate, so that an unusable
/// -o costs no run.
void ensure_output_folder(const std::string& directory);

/// The files any sepdyn command writes into a results folder: timeseries.csv, summary.json,
/// report.html, analysis.json, designed.yaml, compare.csv, compare.json (each also as .partial).
const std::vector<std::string>& own_output_files();

/// Makes `directory` ready for one command's results, so that no folder mixes two runs: creates
/// it; if it already holds results (any of own_output_files), throws InputError naming the file
/// and `--force`, unless `replace`, which removes those files and nothing else.
void prepare_output_folder(const std::string& directory, bool replace);

/// Marks `directory` as holding a run in progress: summary.json says `completed: false,
/// running: true` until write_outputs replaces it, so a run killed outright leaves a folder that
/// says so rather than an earlier run's summary beside a new run's files.
void mark_run_started(const ScenarioFile& file, const std::string& directory);

/// Writes the outputs the scenario asks for into `directory` (created if missing) and returns
/// the paths written. A failed run is written all the same: what was recorded is kept. Each file
/// is written under a temporary name and renamed into place when all are written, summary.json
/// last. `csv`, if given, is the stream the run wrote its rows to (open_csv_stream): it is
/// finished and renamed into place instead of the CSV being written again.
std::vector<std::string> write_outputs(
    const ScenarioFile& file,
    const SimulationResult& result,
    const std::string& directory,
    const nlohmann::json& report_extra = nlohmann::json::object(),
    CsvStream* csv = nullptr);

/// The stream for a run's timeseries.csv, at its temporary name in `directory`, if the scenario
/// writes one (else empty). Hook it to SimulationOptions::on_sample and pass it to
/// write_outputs.
std::unique_ptr<CsvStream> open_csv_stream(const ScenarioFile& file, const std::string& directory);

}  // namespace sepdyn
