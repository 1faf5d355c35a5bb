#include "sepdyn/io/run_outputs.hpp"

#include <filesystem>
#include <memory>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/csv.hpp"
#include "sepdyn/io/report.hpp"
#include "sepdyn/io/summary.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace sepdyn {

void ensure_output_folder(const std::string& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec || !std::filesystem::is_directory(directory)) {
    throw InputError("output folder '" + directory + "': cannot be created (" +
                     (ec ? ec.message() : std::string("it exists and is not a folder")) + ")");
  }
}

const std::vector<std::string>& own_output_files() {
  static const std::vector<std::string> files = [] {
    std::vector<std::string> names;
    for (const char* f : {"timeseries.csv", "summary.json", "report.html", "analysis.json",
                          "designed.yaml", "compare.csv", "compare.json"}) {
      names.emplace_back(f);
      names.push_back(std::string(f) + ".partial");
    }
    return names;
  }();
  return files;
}

void prepare_output_folder(const std::string& directory, bool replace) {
  ensure_output_folder(directory);
  const std::filesystem::path dir(directory);
  for (const std::string& name : own_output_files()) {
    std::error_code ec;
    if (!std::filesystem::exists(dir / name, ec)) continue;
    if (!replace) {
      throw InputError("output folder '" + directory + "': holds the results of an earlier run (" +
                       name +
                       "); pass --force to replace them (only sepdyn's own files are removed), "
                       "or choose another -o");
    }
    std::filesystem::remove(dir / name, ec);
    if (ec) {
      throw InputError("output folder '" + directory + "': cannot remove the earlier " + name +
                       " (" + ec.message() + ")");
    }
  }
}

void mark_run_started(const ScenarioFile& file, const std::string& directory) {
  ensure_output_folder(directory);
  const std::filesystem::path dir(directory);
  nlohmann::json running = {{"completed", false},
                            {"running", true},
                            {"source", file.source},
                            {"note",
                             "the run writing this folder has not finished; the other "
                             "files here may be an earlier run's"}};
  const std::string path = (dir / "summary.json").string(), partial = path + ".partial";
  write_summary(running, partial);
  std::filesystem::rename(partial, path);
}

namespace {
const char* const kCsvName = "timeseries.csv";
std::string partial_name(const std::filesystem::path& dir, const char* name) {
  return (dir / name).string() + ".partial";
}
}  // namespace

std::unique_ptr<CsvStream> open_csv_stream(const ScenarioFile& file, const std::string& directory) {
  if (!file.outputs.csv) return nullptr;
  ensure_output_folder(directory);
  return std::make_unique<CsvStream>(partial_name(directory, kCsvName),
                                     make_trajectory(*file.scenario.system));
}

std::vector<std::string> write_outputs(const ScenarioFile& file,
                                       const SimulationResult& result,
                                       const std::string& directory,
                                       const nlohmann::json& report_extra,
                                       CsvStream* csv) {
  ensure_output_folder(directory);
  const std::filesystem::path dir(directory);
  // every file goes to a .partial name first and is renamed into place once all are written,
  // the summary last: a folder holds one run's whole set, or a summary that says it does not
  std::vector<std::string> written;
  std::vector<std::pair<std::string, std::string>> renames;
  const auto target = [&](const char* name) {
    written.push_back((dir / name).string());
    renames.emplace_back(partial_name(dir, name), written.back());
    return renames.back().first;
  };
  try {
    const std::string csv_path = file.outputs.csv ? target(kCsvName) : std::string();
    const std::string report_path = file.outputs.report ? target("report.html") : std::string();
    const std::string summary_path = file.outputs.summary ? target("summary.json") : std::string();
    // the table is formatted and written on the stream's own thread, beside the summary and the
    // report on this one
    std::unique_ptr<CsvStream> own;
    if (!csv && file.outputs.csv) {
      own = std::make_unique<CsvStream>(csv_path, result.trajectory);
      csv = own.get();
    }
    if (csv) {
      SEPDYN_DEMAND(csv->path() == csv_path);
      csv->append_remaining_rows(result.trajectory);
    }
    const nlohmann::json summary = make_summary(file, result);
    if (file.outputs.report) write_report(file, result, summary, report_path, report_extra);
    if (file.outputs.summary) write_summary(summary, summary_path);
    if (csv) csv->close();
  } catch (...) {
    std::error_code ignored;
    for (const auto& [from, to] : renames) std::filesystem::remove(from, ignored);
    throw;
  }
  for (const auto& [from, to] : renames) std::filesystem::rename(from, to);
  return written;
}

}  // namespace sepdyn
