#pragma once
/// \file
/// A recorded time series: named columns with units, one row per output time.

#include <string>
#include <utility>
#include <vector>

namespace sepdyn {

/// Column-named table of samples (row-major).
class Trajectory {
 public:
  /// Adds a column; all columns must be added before the first row.
  void add_column(std::string name, std::string unit);
  /// Sets a column's unit (e.g. for a table read back from CSV, which holds none).
  void set_unit(std::size_t column, std::string unit) { units_.at(column) = std::move(unit); }
  /// Appends a row (size must equal num_columns()).
  void add_row(const std::vector<double>& row);
  /// Appends a row of num_columns() zeros and returns it to be filled (valid until the next
  /// row is added): a row without a temporary.
  double* new_row();
  /// Room for `rows` rows (of the columns added so far) without reallocating.
  void reserve_rows(std::size_t rows) { values_.reserve(rows * num_columns()); }

  std::size_t num_columns() const { return names_.size(); }
  std::size_t num_rows() const { return num_columns() ? values_.size() / num_columns() : 0; }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::string>& units() const { return units_; }
  /// Index of a column; throws InputError if unknown.
  std::size_t column(const std::string& name) const;
  double at(std::size_t row, std::size_t column) const {
    return values_[row * num_columns() + column];
  }
  double at(std::size_t row, const std::string& name) const { return at(row, column(name)); }
  /// The values of `row` and the rows after it, contiguous (row-major); valid until a row is added.
  const double* row_data(std::size_t row) const { return values_.data() + row * num_columns(); }
  /// A whole column as a vector.
  std::vector<double> series(const std::string& name) const;

 private:
  std::vector<std::string> names_, units_;
  std::vector<double> values_;
};

}  // namespace sepdyn
