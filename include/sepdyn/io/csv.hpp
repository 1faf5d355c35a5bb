#pragma once
/// \file
/// Time series as CSV: a header of column names, then one row per sample (full precision).

#include <iosfwd>
#include <string>

#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn {

/// Writes the trajectory as CSV to a stream.
void write_csv(const Trajectory& trajectory, std::ostream& out);
/// Writes the trajectory as CSV to a file; throws InputError if it cannot be written.
void write_csv(const Trajectory& trajectory, const std::string& path);

}  // namespace sepdyn
