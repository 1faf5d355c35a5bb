#pragma once
/// \file
/// Time series as CSV: a header of column names, then one row per sample. Numbers are written
/// in the shortest form that reads back to the same double (std::to_chars), so a CSV holds
/// the run's values exactly.

#include <cstddef>
#include <fstream>
#include <iosfwd>
#include <string>

#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn {

/// A CSV file written as a run records it: the header at once, then rows in blocks of about
/// 64 kB, each flushed to disk, so that a run killed outright leaves its rows up to the last
/// block. Not thread-safe.
class CsvStream {
 public:
  /// Opens `path` and writes the header of `trajectory`'s columns; throws InputError if the file
  /// cannot be opened.
  CsvStream(std::string path, const Trajectory& trajectory);
  /// Appends the rows of `trajectory` not written yet (the trajectory only grows).
  void append_new_rows(const Trajectory& trajectory);
  /// Writes what is buffered and closes the file; throws InputError if a write failed.
  void close();
  const std::string& path() const { return path_; }

 private:
  void flush_block();
  std::string path_;
  std::ofstream out_;
  std::string block_;
  std::size_t rows_written_ = 0;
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

}  // namespace sepdyn
