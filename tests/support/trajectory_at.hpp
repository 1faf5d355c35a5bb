#pragma once
// A recorded column at any time: linear between the samples around it (events fall between
// output times), the last sample beyond the end.

#include <string>

#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn::test {

inline double at_time(const Trajectory& tr, const std::string& column, double t) {
  for (std::size_t i = 1; i < tr.num_rows(); ++i) {
    const double t0 = tr.at(i - 1, 0), t1 = tr.at(i, 0);
    if (t1 < t) continue;
    const double u = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
    return tr.at(i - 1, column) + u * (tr.at(i, column) - tr.at(i - 1, column));
  }
  return tr.at(tr.num_rows() - 1, column);
}

}  // namespace sepdyn::test
