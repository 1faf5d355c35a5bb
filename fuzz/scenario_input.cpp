#include "scenario_input.hpp"

#include <exception>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn::fuzz {

Outcome check_scenario_text(const std::uint8_t* data, std::size_t size, std::string* message) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse_scenario(text, "<fuzz>");
    return Outcome::kValid;
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return Outcome::kRejected;
  } catch (const std::exception& e) {
    if (message) *message = e.what();
    return Outcome::kInternal;
  }
}

}  // namespace sepdyn::fuzz
