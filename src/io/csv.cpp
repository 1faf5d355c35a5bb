#include "sepdyn/io/csv.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <ostream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

namespace {

constexpr std::size_t kBlockBytes = 1 << 16;

void append_header(const Trajectory& trajectory, std::string& out) {
  const auto& names = trajectory.names();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c) out += ',';
    out += csv_quoted(names[c]);
  }
  out += '\n';
}

// the shortest text that reads back to the same double (at most 24 characters)
void append_row(const Trajectory& trajectory, std::size_t row, std::string& out) {
  char text[32];
  for (std::size_t c = 0; c < trajectory.num_columns(); ++c) {
    if (c) out += ',';
    const auto r = std::to_chars(text, text + sizeof text, trajectory.at(row, c));
    SEPDYN_DEMAND(r.ec == std::errc());
    out.append(text, r.ptr);
  }
  out += '\n';
}

}  // namespace

std::string csv_quoted(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (const char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

CsvStream::CsvStream(std::string path, const Trajectory& trajectory)
    : path_(std::move(path)), out_(path_, std::ios::binary) {
  if (!out_) throw InputError("output file '" + path_ + "': cannot be opened for writing");
  block_.reserve(2 * kBlockBytes);
  append_header(trajectory, block_);
  flush_block();
}

void CsvStream::append_new_rows(const Trajectory& trajectory) {
  for (; rows_written_ < trajectory.num_rows(); ++rows_written_) {
    append_row(trajectory, rows_written_, block_);
    if (block_.size() >= kBlockBytes) flush_block();
  }
}

void CsvStream::flush_block() {
  out_.write(block_.data(), static_cast<std::streamsize>(block_.size()));
  out_.flush();
  block_.clear();
}

void CsvStream::close() {
  if (!out_.is_open()) return;
  flush_block();
  out_.close();
  if (!out_) throw InputError("output file '" + path_ + "': write failed");
}

void write_csv(const Trajectory& trajectory, std::ostream& out) {
  std::string text;
  append_header(trajectory, text);
  for (std::size_t r = 0; r < trajectory.num_rows(); ++r) {
    append_row(trajectory, r, text);
    if (text.size() >= kBlockBytes) {
      out << text;
      text.clear();
    }
  }
  out << text;
}

void write_csv(const Trajectory& trajectory, const std::string& path) {
  CsvStream csv(path, trajectory);
  csv.append_new_rows(trajectory);
  csv.close();
}

namespace {

// the fields of a header line, undoing csv_quoted
std::vector<std::string> header_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

Trajectory read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("'" + path + "': cannot be opened for reading");
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw InputError("'" + path + "': empty, expected a header of column names");
  if (line.back() == '\r') line.pop_back();
  Trajectory trajectory;
  for (std::string& name : header_fields(line)) trajectory.add_column(std::move(name), "");
  const std::size_t columns = trajectory.num_columns();
  std::vector<double> row(columns);
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    // a last line without its line break was cut short by a run killed while writing
    const bool cut_short = in.eof();
    const char* at = line.data();
    const char* const end = line.data() + line.size();
    std::size_t c = 0;
    bool more = true;  // a field follows
    for (; c < columns && more; ++c) {
      const char* comma = std::find(at, end, ',');
      const auto r = std::from_chars(at, comma, row[c]);
      if (r.ec != std::errc() || r.ptr != comma) {
        if (cut_short) return trajectory;
        throw InputError("'" + path + "' line " + std::to_string(number) + ", column '" +
                         trajectory.names()[c] + "': '" + std::string(at, comma) +
                         "' is not a number");
      }
      more = comma != end;
      at = more ? comma + 1 : end;
    }
    if (c < columns || more) {
      if (cut_short) break;
      throw InputError("'" + path + "' line " + std::to_string(number) + ": " +
                       (more ? "more than " + std::to_string(columns) : std::to_string(c)) +
                       " fields, expected " + std::to_string(columns));
    }
    trajectory.add_row(row);
  }
  return trajectory;
}

}  // namespace sepdyn
