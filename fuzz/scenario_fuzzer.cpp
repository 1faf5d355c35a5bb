// libFuzzer target: any byte string as a scenario file. Bad input must end in an InputError;
// anything else (another exception, a sanitizer report, a crash, a hang) is a finding.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "scenario_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string message;
  if (sepdyn::fuzz::check_scenario_text(data, size, &message) == sepdyn::fuzz::Outcome::kInternal) {
    std::fprintf(stderr, "internal error: %s\n", message.c_str());
    std::abort();
  }
  return 0;
}
