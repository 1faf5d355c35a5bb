#include "sepdyn/io/run_outputs.hpp"

#include <filesystem>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/csv.hpp"
#include "sepdyn/io/report.hpp"
#include "sepdyn/io/summary.hpp"

namespace sepdyn {

void ensure_output_folder(const std::string& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec || !std::filesystem::is_directory(directory)) {
    throw InputError("output folder '" + directory + "': cannot be created (" +
                     (ec ? ec.message() : std::string("it exists and is not a folder")) + ")");
  }
}

std::vector<std::string> write_outputs(const ScenarioFile& file,
                                       const SimulationResult& result,
                                       const std::string& directory,
                                       const nlohmann::json& report_extra) {
  ensure_output_folder(directory);
  const std::filesystem::path dir(directory);
  std::vector<std::string> written;
  if (file.outputs.csv) {
    written.push_back((dir / "timeseries.csv").string());
    write_csv(result.trajectory, written.back());
  }
  const nlohmann::json summary = make_summary(file, result);
  if (file.outputs.summary) {
    written.push_back((dir / "summary.json").string());
    write_summary(summary, written.back());
  }
  if (file.outputs.report) {
    written.push_back((dir / "report.html").string());
    write_report(file, result, summary, written.back(), report_extra);
  }
  return written;
}

}  // namespace sepdyn
