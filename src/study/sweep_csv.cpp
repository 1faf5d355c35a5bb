// sweep.csv on disk: the header, a row per run, and the table kept through a resume or a kill.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "number_text.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/csv.hpp"
#include "sepdyn/study/sweep.hpp"

namespace sepdyn {
namespace {

std::string field_text(double v) {
  return std::isnan(v) ? "" : detail::number_text(v);
}

std::string header_line(const SweepSpec& spec) {
  std::ostringstream out;
  out << "run";
  for (const ParameterAxis& a : spec.grid) out << ',' << csv_quoted(a.path);
  for (const RandomAxis& a : spec.random) out << ',' << csv_quoted(a.path);
  out << ",status,end_time_s,first_event_time_s,first_event,min_normal_N,friction_needed,"
         "energy_residual_J,wall_time_s";
  for (const SweepMetric& m : spec.metrics) out << ',' << csv_quoted(m.name());
  out << ",message,set\n";
  return out.str();
}

std::string row_line(const SweepRow& r) {
  std::ostringstream out;
  out << r.run;
  for (const double v : r.values) out << ',' << detail::number_text(v);
  out << ',' << r.status << ',' << field_text(r.end_time) << ',' << field_text(r.first_event_time)
      << ',' << csv_quoted(r.first_event) << ',' << field_text(r.min_normal) << ','
      << field_text(r.friction_needed) << ',' << field_text(r.energy_residual) << ','
      << field_text(r.wall_time);
  for (const double v : r.metrics) out << ',' << field_text(v);
  out << ',' << csv_quoted(r.message.substr(0, 200)) << ',' << csv_quoted(r.set) << '\n';
  return out.str();
}

// the run index a row line starts with; false for anything else
bool run_of(const std::string& line, std::size_t& run) {
  const auto comma = line.find(',');
  if (comma == 0 || comma == std::string::npos) return false;
  const std::string index = line.substr(0, comma);
  if (index.find_first_not_of("0123456789") != std::string::npos) return false;
  run = static_cast<std::size_t>(std::stoull(index));
  return true;
}

// the file's lines that end in a line break: a line a kill cut short is not a row
std::vector<std::string> whole_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (in.eof()) break;  // no line break after it
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace

void write_sweep_csv(const SweepSpec& spec,
                     const std::vector<SweepRow>& rows,
                     const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw InputError("output file '" + path + "': cannot be opened for writing");
  out << header_line(spec);
  for (const SweepRow& r : rows) out << row_line(r);
  if (!out) throw InputError("output file '" + path + "': write failed");
}

void check_resumable(const SweepSpec& spec, const std::string& path) {
  std::ifstream in(path);
  std::string first;  // the header alone: runs_in_sweep_csv reads the rows
  if (!std::getline(in, first) || in.eof()) return;  // no whole line: no table yet
  std::string header = header_line(spec);
  header.pop_back();  // its line break
  if (first != header)
    throw InputError("output file '" + path + "': holds another sweep's table (its columns: " +
                     first + "; this sweep's: " + header +
                     "); resume it with the same axes and --metrics, or pass --force to "
                     "replace it");
}

std::set<std::size_t> runs_in_sweep_csv(const std::string& path) {
  std::set<std::size_t> runs;
  const std::vector<std::string> lines = whole_lines(path);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::size_t run = 0;
    if (run_of(lines[i], run)) runs.insert(run);
  }
  return runs;
}

SweepCsv::SweepCsv(const SweepSpec& spec, std::string path, bool resume) : path_(std::move(path)) {
  std::vector<std::string> kept;
  if (resume && std::filesystem::exists(path_)) kept = whole_lines(path_);
  std::ofstream out(path_, std::ios::trunc);
  if (!out) throw InputError("output file '" + path_ + "': cannot be opened for writing");
  if (kept.empty()) {
    out << header_line(spec);
  } else {
    for (const std::string& line : kept) out << line << '\n';  // less a line cut short
  }
  if (!out) throw InputError("output file '" + path_ + "': write failed");
  out.close();
  file_.open(path_, std::ios::app);
  if (!file_) throw InputError("output file '" + path_ + "': cannot be opened for writing");
}

void SweepCsv::add(const SweepRow& row) {
  const std::string line = row_line(row);
  const std::lock_guard<std::mutex> hold(lock_);
  file_ << line;
  file_.flush();  // on disk now: a sweep killed outright keeps every run finished
}

void SweepCsv::put_in_run_order() {
  const std::lock_guard<std::mutex> hold(lock_);
  file_.close();
  std::vector<std::string> lines = whole_lines(path_);
  if (lines.empty()) return;
  const auto index = [](const std::string& line) {
    std::size_t run = 0;
    return run_of(line, run) ? run : static_cast<std::size_t>(-1);
  };
  std::stable_sort(lines.begin() + 1, lines.end(),
                   [&](const std::string& a, const std::string& b) { return index(a) < index(b); });
  // through a file beside it: a kill now leaves the table as it was, not half written
  const std::string next = path_ + ".sorting";
  {
    std::ofstream out(next, std::ios::trunc);
    for (const std::string& line : lines) out << line << '\n';
    if (!out) throw InputError("output file '" + next + "': write failed");
  }
  std::filesystem::rename(next, path_);
}

}  // namespace sepdyn
