#pragma once
/// \file
/// Time series as CSV: a header of column names, then one row per sample. Numbers are written
/// in the shortest form that reads back to the same double (std::to_chars), so a CSV holds
/// the run's values exactly.

#include <condition_variable>
#include <cstddef>
#include <fstream>
#include <iosfwd>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn {

/// A CSV file written as a run records it: the header at once, then rows in blocks of about
/// 64 kB, each flushed to disk, so that a run killed outright leaves its rows up to the last
/// block. The rows are formatted and written on a thread of the stream's own: the run only copies
/// its new rows into a queue, so the text costs it nothing. One thread appends and closes.
class CsvStream {
 public:
  /// Opens `path` and writes the header of `trajectory`'s columns; throws InputError if the file
  /// cannot be opened.
  CsvStream(std::string path, const Trajectory& trajectory);
  ~CsvStream();
  CsvStream(const CsvStream&) = delete;
  CsvStream& operator=(const CsvStream&) = delete;
  /// Queues the rows of `trajectory` not queued yet (the trajectory only grows), once there are
  /// a few of them: a run calls this at every sample.
  void append_new_rows(const Trajectory& trajectory);
  /// Queues every row not queued yet (before close()).
  void append_remaining_rows(const Trajectory& trajectory);
  /// Writes every queued row and closes the file; throws InputError if a write failed.
  void close();
  const std::string& path() const { return path_; }

 private:
  void write_rows();  // the writer thread
  std::string path_;
  std::ofstream out_;
  std::size_t columns_ = 0, rows_queued_ = 0, rows_notified_ = 0;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<double> queue_;  // row-major values waiting for the writer (under mutex_)
  bool closing_ = false;       // under mutex_
  bool failed_ = false;        // set by the writer, read after it has joined
  std::thread writer_;
};

/// A field as RFC 4180 has it: quoted (its quotes doubled) when it holds a comma, a quote or a
/// line break.
std::string csv_quoted(const std::string& field);

/// Writes the trajectory as CSV to a stream.
void write_csv(const Trajectory& trajectory, std::ostream& out);
/// Writes the trajectory as CSV to a file; throws InputError if it cannot be written.
void write_csv(const Trajectory& trajectory, const std::string& path);

/// Reads a CSV as write_csv writes it (a header of names, quoted as csv_quoted quotes them, then
/// rows of numbers; "nan" and "inf" allowed) into a trajectory with empty units. A last line
/// without its line break that does not hold a whole row (a run killed while writing) is dropped.
/// Throws InputError naming the file, the line and the field for a file that cannot be read or a
/// field that is not a number.
Trajectory read_csv(const std::string& path);

/// Reads any CSV (RFC 4180: quoted fields, doubled quotes, line breaks inside quotes) as records
/// of text fields, the header first; throws InputError if the file cannot be read.
std::vector<std::vector<std::string>> read_csv_records(const std::string& path);

}  // namespace sepdyn
