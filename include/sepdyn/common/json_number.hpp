#pragma once
/// \file
/// A double as JSON: JSON has no NaN or infinity, so a value that is not finite is null.

#include <cmath>

#include <nlohmann/json.hpp>

namespace sepdyn {

inline nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace sepdyn
