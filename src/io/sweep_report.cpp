#include "sepdyn/io/sweep_report.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "page_template.hpp"
#include "report_assets.hpp"
#include <nlohmann/json.hpp>

#include "sepdyn/common/error.hpp"
#include "sepdyn/common/json_number.hpp"
#include "sepdyn/io/csv.hpp"

namespace sepdyn {
namespace {

// sweep.csv's text columns; every other is a number (empty: none)
const std::set<std::string> kTextColumns = {"status", "first_event", "message", "set"};

double number(const std::string& text) {
  double v = NAN;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  return r.ec == std::errc() && r.ptr == text.data() + text.size() ? v : NAN;
}

}  // namespace

void write_sweep_report(const std::string& folder) {
  const std::filesystem::path dir(folder);
  const std::vector<std::vector<std::string>> records =
      read_csv_records((dir / "sweep.csv").string());
  if (records.empty())
    throw InputError("'" + (dir / "sweep.csv").string() + "': empty (expected a header and rows)");
  std::ifstream json_in(dir / "sweep.json");
  if (!json_in)
    throw InputError("'" + (dir / "sweep.json").string() + "': cannot be opened for reading");
  const nlohmann::json sweep = nlohmann::json::parse(json_in, nullptr, false);
  if (sweep.is_discarded()) throw InputError("'" + (dir / "sweep.json").string() + "': not JSON");

  const std::vector<std::string>& header = records.front();
  nlohmann::json columns = nlohmann::json::object();
  for (std::size_t c = 0; c < header.size(); ++c) {
    nlohmann::json column = nlohmann::json::array();
    const bool text = kTextColumns.count(header[c]) > 0;
    for (std::size_t r = 1; r < records.size(); ++r) {
      const std::string field = c < records[r].size() ? records[r][c] : "";
      column.push_back(text ? nlohmann::json(field) : number_or_null(number(field)));
    }
    columns[header[c]] = column;
  }
  // the axes, in the table's order (grid, then random), and the numbers worth drawing
  nlohmann::json axes = nlohmann::json::array(), metrics = nlohmann::json::array();
  for (const char* group : {"grid", "random"})
    for (const auto& a : sweep.value(group, nlohmann::json::array())) axes.push_back(a["path"]);
  for (const std::string& name : header) {
    const bool axis = std::find(axes.begin(), axes.end(), name) != axes.end();
    if (!axis && name != "run" && !kTextColumns.count(name)) metrics.push_back(name);
  }
  const auto grid = sweep.value("grid", nlohmann::json::array());
  const bool heat_map = grid.size() == 2 && sweep.value("random", nlohmann::json::array()).empty();
  nlohmann::json data = {{"title", std::filesystem::path(sweep.value("file", "")).stem().string()},
                         {"sweep", sweep},
                         {"axes", axes},
                         {"metrics", metrics},
                         {"columns", columns},
                         {"heat_map", heat_map}};
  const std::string text = data.dump();
  const std::string path = (dir / "report.html").string();
  std::ofstream out(path);
  if (!out) throw InputError("output file '" + path + "': cannot be opened for writing");
  io::write_page(out, report_assets::kSweepTemplate,
                 {{"/*UPLOT_CSS*/", report_assets::kUplotCss, false},
                  {"/*UPLOT_JS*/", report_assets::kUplotJs, false},
                  {"/*SWEEP_DATA*/", text, true}});
  if (!out.flush()) throw InputError("output file '" + path + "': write failed");
}

}  // namespace sepdyn
