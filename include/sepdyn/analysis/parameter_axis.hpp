#pragma once
/// \file
/// A range of values for one scenario field (any `--set` path), as `PATH=FROM:TO:COUNT`: the
/// axis of `analyze --along` and of a `sweep --grid`.

#include <string>
#include <vector>

namespace sepdyn {

/// `PATH=a:b:n`: n >= 2 values from a to b (a < b), ends included.
struct ParameterAxis {
  std::string path;
  double from = 0.0, to = 0.0;
  int count = 0;
  std::vector<double> values() const;
};

/// Parses `PATH=a:b:n`; throws InputError naming `field` (the option) otherwise.
ParameterAxis parse_parameter_axis(const std::string& field, const std::string& text);

}  // namespace sepdyn
