#include "sepdyn/analysis/parameter_axis.hpp"

#include <cmath>
#include <cstdlib>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

std::vector<double> ParameterAxis::values() const {
  std::vector<double> out;
  for (int i = 0; i < count; ++i)
    out.push_back(from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1));
  return out;
}

ParameterAxis parse_parameter_axis(const std::string& field, const std::string& text) {
  const std::string rule = "expected PATH=FROM:TO:COUNT, e.g. controller.kp=0:400:41";
  const auto eq = text.rfind('=');
  if (eq == std::string::npos || eq == 0) throw InputError(field + " = " + text + ": " + rule);
  ParameterAxis a;
  a.path = text.substr(0, eq);
  const std::string range = text.substr(eq + 1);
  char* end = nullptr;
  const char* p = range.c_str();
  a.from = std::strtod(p, &end);
  if (end == p || *end != ':') throw InputError(field + " = " + text + ": " + rule);
  p = end + 1;
  a.to = std::strtod(p, &end);
  if (end == p || *end != ':') throw InputError(field + " = " + text + ": " + rule);
  p = end + 1;
  const long n = std::strtol(p, &end, 10);
  if (end == p || *end != '\0') throw InputError(field + " = " + text + ": " + rule);
  check_input(std::isfinite(a.from) && std::isfinite(a.to) && a.from < a.to, field, text,
              "the range must be finite, not empty and not reversed (FROM < TO)");
  check_input(n >= 2 && n <= 100000, field, text, "COUNT must be in [2, 100000]");
  a.count = static_cast<int>(n);
  return a;
}

}  // namespace sepdyn
