#pragma once
/// \file
/// A sweep's report.html, made from its folder's sweep.csv and sweep.json alone: each metric
/// against each axis (a scatter), or over the two axes of a 2-D grid (a heat map), with the
/// failed and invalid runs marked and listed. Self-contained, as report.html is.

#include <string>

namespace sepdyn {

/// Writes `folder`/report.html from `folder`/sweep.csv and `folder`/sweep.json; throws
/// InputError naming the file that is missing or cannot be read.
void write_sweep_report(const std::string& folder);

}  // namespace sepdyn
