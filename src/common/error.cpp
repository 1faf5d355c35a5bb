#include "sepdyn/common/error.hpp"

#include <sstream>

namespace sepdyn::detail {

void demand_failed(const char* condition, const char* file, int line) {
  std::ostringstream out;
  out << "sepdyn internal error: " << condition << " failed at " << file << ":" << line
      << " (please report this)";
  throw std::logic_error(out.str());
}

}  // namespace sepdyn::detail
