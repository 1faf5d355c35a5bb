#pragma once
/// \file
/// One fuzz input through the scenario parser and validator, shared by the libFuzzer target and
/// the corpus test so that both hold the same contract.

#include <cstddef>
#include <cstdint>
#include <string>

namespace sepdyn::fuzz {

/// What a scenario text did to the parser and validator.
enum class Outcome {
  kValid,     ///< parsed, validated and evaluated once at its initial state
  kRejected,  ///< an InputError: bad input, reported with its field
  kInternal,  ///< any other exception: a sepdyn bug (exit 4 from the command line)
};

/// Parses `size` bytes as a scenario file, as `sepdyn check` does. `message` receives the
/// exception's text for the two error outcomes.
Outcome check_scenario_text(const std::uint8_t* data, std::size_t size, std::string* message);

}  // namespace sepdyn::fuzz
