#pragma once
// Private: a number as a sweep writes it, in a --set line and in sweep.csv: every bit (%.17g).

#include <cstdio>
#include <string>

namespace sepdyn::detail {

inline std::string number_text(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace sepdyn::detail
