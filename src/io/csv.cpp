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
// rows the run hands the writer at a time: a lock and a copy per sample cost the run more
// than the table's formatting on the writer's core (which writes whole blocks anyway)
constexpr std::size_t kRowsPerHandOver = 32;

void append_header(const Trajectory& trajectory, std::string& out) {
  const auto& names = trajectory.names();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c) out += ',';
    out += csv_quoted(names[c]);
  }
  out += '\n';
}

// a row's characters at most: each value's shortest text (at most 24) and its separator
constexpr std::size_t max_row_chars(std::size_t columns) {
  return 25 * columns + 1;
}

// A row of values as text, written at `out` (max_row_chars(columns) free), each the shortest
// that reads back to the same double; returns the end. Formatted straight into the buffer: an
// append per value was most of the table's time.
char* format_row(const double* values, std::size_t columns, char* out) {
  for (std::size_t c = 0; c < columns; ++c) {
    if (c) *out++ = ',';
    const auto r = std::to_chars(out, out + 24, values[c]);
    SEPDYN_DEMAND(r.ec == std::errc());
    out = r.ptr;
  }
  *out++ = '\n';
  return out;
}

// Rows formatted into a block of about kBlockBytes, written out whole: only whole rows reach
// the file, so a run killed outright leaves no half row.
class RowBlock {
 public:
  explicit RowBlock(std::size_t columns)
      : columns_(columns), block_(kBlockBytes + max_row_chars(columns)) {}
  // true when the row filled the block and it was written to `out`
  bool add(const double* row, std::ostream& out) {
    used_ =
        static_cast<std::size_t>(format_row(row, columns_, block_.data() + used_) - block_.data());
    if (used_ < kBlockBytes) return false;
    write(out);
    return true;
  }
  void write(std::ostream& out) {
    out.write(block_.data(), static_cast<std::streamsize>(used_));
    used_ = 0;
  }

 private:
  std::size_t columns_;
  std::vector<char> block_;  // a block and one more row
  std::size_t used_ = 0;
};

}  // namespace

std::string csv_quoted(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (const char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

CsvStream::CsvStream(std::string path, const Trajectory& trajectory)
    : path_(std::move(path)), out_(path_, std::ios::binary), columns_(trajectory.num_columns()) {
  if (!out_) throw InputError("output file '" + path_ + "': cannot be opened for writing");
  std::string header;
  append_header(trajectory, header);
  out_.write(header.data(), static_cast<std::streamsize>(header.size()));
  out_.flush();
  writer_ = std::thread([this] { write_rows(); });
}

CsvStream::~CsvStream() {
  try {
    close();
  } catch (const InputError&) {  // a destructor does not throw: close() reports it
  }
}

void CsvStream::append_new_rows(const Trajectory& trajectory) {
  if (trajectory.num_rows() >= rows_queued_ + kRowsPerHandOver) append_remaining_rows(trajectory);
}

void CsvStream::append_remaining_rows(const Trajectory& trajectory) {
  const std::size_t rows = trajectory.num_rows();
  if (rows <= rows_queued_) return;
  {
    // the rows are contiguous (row-major): one copy
    const double* from = trajectory.row_data(rows_queued_);
    const std::lock_guard lock(mutex_);
    queue_.insert(queue_.end(), from, from + (rows - rows_queued_) * columns_);
  }
  rows_queued_ = rows;
  // the writer wakes for a block's worth (a wake-up per row costs the run a context switch)
  if ((rows_queued_ - rows_notified_) * columns_ >= kBlockBytes / 16) {
    rows_notified_ = rows_queued_;
    wake_.notify_one();
  }
}

void CsvStream::write_rows() {
  std::vector<double> values;
  RowBlock block(columns_);
  for (bool last = false; !last;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      values.swap(queue_);
      last = closing_;  // nothing is queued after close(): this batch is the last
    }
    for (std::size_t i = 0; i + columns_ <= values.size(); i += columns_) {
      if (block.add(values.data() + i, out_)) out_.flush();
    }
    values.clear();
  }
  block.write(out_);
  out_.flush();
  failed_ = !out_;
}

void CsvStream::close() {
  if (!writer_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    closing_ = true;
  }
  wake_.notify_one();
  writer_.join();
  out_.close();
  if (failed_ || !out_) throw InputError("output file '" + path_ + "': write failed");
}

void write_csv(const Trajectory& trajectory, std::ostream& out) {
  std::string header;
  append_header(trajectory, header);
  out << header;
  RowBlock block(trajectory.num_columns());
  for (std::size_t r = 0; r < trajectory.num_rows(); ++r) block.add(trajectory.row_data(r), out);
  block.write(out);
}

void write_csv(const Trajectory& trajectory, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError("output file '" + path + "': cannot be opened for writing");
  write_csv(trajectory, out);
  if (!out.flush()) throw InputError("output file '" + path + "': write failed");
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

std::vector<std::vector<std::string>> read_csv_records(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("'" + path + "': cannot be opened for reading");
  std::vector<std::vector<std::string>> records;
  std::string record, line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    record += line;
    // an odd count of quotes: a quoted field holds a line break, and the record goes on
    if (std::count(record.begin(), record.end(), '"') % 2 == 1) {
      record += '\n';
      continue;
    }
    if (!record.empty()) records.push_back(header_fields(record));
    record.clear();
  }
  return records;
}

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
