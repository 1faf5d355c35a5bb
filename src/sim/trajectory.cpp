#include "sepdyn/sim/trajectory.hpp"

#include "sepdyn/common/error.hpp"

namespace sepdyn {

void Trajectory::add_column(std::string name, std::string unit) {
  SEPDYN_DEMAND(values_.empty());
  names_.push_back(std::move(name));
  units_.push_back(std::move(unit));
}

void Trajectory::add_row(const std::vector<double>& row) {
  SEPDYN_DEMAND(row.size() == num_columns());
  values_.insert(values_.end(), row.begin(), row.end());
}

double* Trajectory::new_row() {
  SEPDYN_DEMAND(num_columns() > 0);
  values_.resize(values_.size() + num_columns(), 0.0);
  return values_.data() + values_.size() - num_columns();
}

std::size_t Trajectory::column(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return i;
  }
  throw InputError(detail::field_message("column", "'" + name + "'", "no such column"));
}

std::vector<double> Trajectory::series(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> out(num_rows());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = at(r, c);
  return out;
}

}  // namespace sepdyn
