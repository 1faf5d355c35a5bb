#pragma once
/// \file
/// The commonest input rule, a finite positive value, named once.

#include <cmath>
#include <string>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

/// Throws InputError("<field> = <value>: must be finite and > 0 (<unit>)") unless it is.
inline void check_positive(const std::string& field, double value, const std::string& unit) {
  check_input(std::isfinite(value) && value > 0.0, field, value,
              "must be finite and > 0 (" + unit + ")");
}

}  // namespace sepdyn
