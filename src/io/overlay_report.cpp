#include "sepdyn/io/overlay_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "sepdyn/common/error.hpp"
#include "sepdyn/common/json_number.hpp"
#include "sepdyn/io/csv.hpp"
#include "sepdyn/io/report.hpp"

namespace sepdyn {
namespace {

// a member of an object (an empty value if there is none): no temporary to iterate
const nlohmann::json& member(const nlohmann::json& object, const char* key) {
  static const nlohmann::json none;
  const auto at = object.find(key);
  return at == object.end() ? none : *at;
}

// the names of a summary's group (plots.angles, ...), in the order of the first run that has
// each, so that every run's signals are drawn
std::vector<std::string> union_of(const std::vector<RunFolder>& runs, const std::string& group) {
  std::vector<std::string> out;
  for (const RunFolder& run : runs) {
    for (const auto& name : member(member(run.summary, "plots"), group.c_str())) {
      if (std::find(out.begin(), out.end(), name.get<std::string>()) == out.end())
        out.push_back(name.get<std::string>());
    }
  }
  return out;
}

bool has_column(const Trajectory& tr, const std::string& name) {
  return std::find(tr.names().begin(), tr.names().end(), name) != tr.names().end();
}

// the largest |x(t) - x(0)| of a column (NaN: no such column or no rows)
double excursion(const Trajectory& tr, const std::string& name) {
  if (!has_column(tr, name) || tr.num_rows() == 0) return NAN;
  const std::size_t c = tr.column(name);
  double out = 0.0;
  for (std::size_t r = 0; r < tr.num_rows(); ++r) {
    const double d = std::abs(tr.at(r, c) - tr.at(0, c));
    if (std::isfinite(d)) out = std::max(out, d);
  }
  return out;
}

}  // namespace

RunFolder read_run_folder(const std::string& folder) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(folder))
    throw InputError("run folder '" + folder + "': not a folder (expected a run's results)");
  RunFolder run;
  run.folder = folder;
  run.label = fs::path(folder).lexically_normal().filename().string();
  if (run.label.empty() || run.label == ".")
    run.label = fs::path(folder).lexically_normal().parent_path().filename().string();
  const std::string summary = (fs::path(folder) / "summary.json").string();
  const std::string csv = (fs::path(folder) / "timeseries.csv").string();
  std::ifstream in(summary);
  if (!in && fs::exists(fs::path(folder) / "sweep.csv"))
    throw InputError("run folder '" + folder +
                     "': holds a sweep (sweep.csv), not a run: the sweep's report is its "
                     "report.html; overlay the runs it kept (" +
                     (fs::path(folder) / "runs" / "run-<index>").string() +
                     ", sepdyn sweep --keep or --keep-if)");
  if (!in)
    throw InputError("run folder '" + folder +
                     "': no summary.json (expected the folder of a finished `sepdyn run`)");
  try {
    run.summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + summary + "': not JSON (" + e.what() + ")");
  }
  if (!run.summary.is_object() || !run.summary.contains("columns"))
    throw InputError("'" + summary + "': not a run's summary (no 'columns')");
  if (!fs::exists(csv))
    throw InputError("run folder '" + folder +
                     "': no timeseries.csv (run it with outputs.csv: true to overlay it)");
  run.trajectory = read_csv(csv);
  // the units from the summary's column list
  for (std::size_t c = 0; c < run.trajectory.num_columns(); ++c) {
    for (const auto& column : run.summary["columns"]) {
      if (column.value("name", "") == run.trajectory.names()[c])
        run.trajectory.set_unit(c, column.value("unit", ""));
    }
  }
  if (!has_column(run.trajectory, "time")) throw InputError("'" + csv + "': no 'time' column");
  return run;
}

nlohmann::json overlay_table(const std::vector<RunFolder>& runs) {
  const std::vector<std::string> angles = union_of(runs, "angles");
  std::vector<std::string> contacts;
  for (const RunFolder& run : runs) {
    for (const auto& [name, c] : member(run.summary, "contacts").items()) {
      if (std::find(contacts.begin(), contacts.end(), name) == contacts.end())
        contacts.push_back(name);
    }
  }
  const bool strategy = std::any_of(
      runs.begin(), runs.end(), [](const RunFolder& r) { return r.summary.contains("strategy"); });
  nlohmann::json columns = {
      "run", "completed", "end time [s]", "support lost at [s]", "support lost by", "events"};
  for (const std::string& c : contacts) columns.push_back("least " + c + ".normal [N]");
  for (const std::string& a : angles) columns.push_back("largest |" + a + " - start| [rad]");
  if (strategy) {
    columns.push_back("ankle share");
    columns.push_back("hip share");
  }
  nlohmann::json rows = nlohmann::json::array();
  for (const RunFolder& run : runs) {
    const nlohmann::json& s = run.summary;
    const Trajectory& tr = run.trajectory;
    nlohmann::json row = nlohmann::json::array();
    row.push_back(run.label);
    row.push_back(s.value("completed", false) ? "yes" : "no: " + s.value("error", std::string()));
    row.push_back(tr.num_rows() ? number_or_null(tr.at(tr.num_rows() - 1, 0)) : nullptr);
    const nlohmann::json& lost = member(s, "support_lost");
    row.push_back(lost.is_object() ? lost["time_s"] : nlohmann::json());
    row.push_back(lost.is_object() ? lost["contact"] : nlohmann::json("none"));
    row.push_back(member(s, "events").size());
    const nlohmann::json& cs = member(s, "contacts");
    for (const std::string& c : contacts) {
      row.push_back(member(member(cs, c.c_str()), "min_normal_N"));
    }
    for (const std::string& a : angles) row.push_back(number_or_null(excursion(tr, a)));
    if (strategy) {
      const nlohmann::json& st = member(s, "strategy");
      row.push_back(member(st, "ankle_share"));
      row.push_back(member(st, "hip_share"));
    }
    rows.push_back(std::move(row));
  }
  return {{"columns", columns}, {"rows", rows}};
}

nlohmann::json make_overlay_data(const std::vector<RunFolder>& runs) {
  nlohmann::json d;
  d["name"] = "overlay of " + std::to_string(runs.size()) + " runs";
  std::string names;
  for (const RunFolder& run : runs) names += (names.empty() ? "" : ", ") + run.label;
  d["description"] = names;
  d["angles"] = union_of(runs, "angles");
  d["forces"] = union_of(runs, "forces");
  d["torques"] = union_of(runs, "torques");
  d["units"] = nlohmann::json::object();
  nlohmann::json list = nlohmann::json::array();
  std::size_t samples = 0, plotted = 0;
  bool completed = true;
  for (const RunFolder& run : runs) {
    const Trajectory& tr = run.trajectory;
    for (std::size_t c = 0; c < tr.num_columns(); ++c) d["units"][tr.names()[c]] = tr.units()[c];
    nlohmann::json events = nlohmann::json::array();
    for (const auto& e : member(run.summary, "events")) {
      events.push_back({{"time", e.value("time", 0.0)},
                        {"label", e.value("contact", "") + " " + e.value("kind", "")}});
    }
    const std::string scenario =
        run.summary.contains("scenario") ? run.summary["scenario"].value("name", "") : "";
    list.push_back({{"label", run.label},
                    {"folder", run.folder},
                    {"scenario", scenario},
                    {"completed", run.summary.value("completed", false)},
                    {"events", events}});
    samples += tr.num_rows();
    plotted += std::min(tr.num_rows(), kMaxPlottedRows);
    completed = completed && run.summary.value("completed", false);
  }
  d["runs"] = list;
  d["samples"] = samples;
  d["plotted_samples"] = plotted;
  d["events"] = nlohmann::json::array();
  d["completed"] = completed;
  d["error"] = completed ? "" : "a run did not complete (see the table)";
  d["overlay"] = overlay_table(runs);
  d["table"] = nlohmann::json::object();
  return d;
}

void write_overlay_report(const std::vector<RunFolder>& runs, const std::string& path) {
  if (runs.empty()) throw InputError("report: no run folders given (expected one or more)");
  std::string columns = "[";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (i) columns += ',';
    columns += columns_text(runs[i].trajectory);
  }
  columns += ']';
  const nlohmann::json data = make_overlay_data(runs);
  std::ofstream out(path);
  if (!out) throw InputError("output file '" + path + "': cannot be opened for writing");
  write_report_page(out, data, "overlay of " + std::to_string(runs.size()) + " runs", columns);
  if (!out.flush()) throw InputError("output file '" + path + "': write failed");
}

}  // namespace sepdyn
