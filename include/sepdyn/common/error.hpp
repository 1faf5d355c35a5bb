#pragma once
/// \file
/// The two error tiers of sepdyn (after Drake's drake_assert.h):
/// - InputError: bad user input (model, scenario, arguments). The message names the field, the
///   value and what was expected.
/// - SimulationError: a run that cannot go on (NaN, integrator failure, singular constraints). It
///   carries the time at which it happened; whatever was recorded before is kept by the caller.
/// - SEPDYN_DEMAND: a broken internal invariant (a bug in sepdyn, not in the input).

#include <sstream>
#include <stdexcept>
#include <string>

namespace sepdyn {

/// Invalid user input: a model field, a scenario value, a command-line argument.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A simulation that cannot continue; `time()` is the simulated time of the failure.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& what, double time) : std::runtime_error(what), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

namespace detail {
[[noreturn]] void demand_failed(const char* condition, const char* file, int line);

/// Formats "<field> = <value>: <rule>" for InputError messages.
template <typename T>
std::string field_message(const std::string& field, const T& value, const std::string& rule) {
  std::ostringstream out;
  out.precision(15);
  out << field << " = " << value << ": " << rule;
  return out.str();
}
}  // namespace detail

/// Throws InputError("<field> = <value>: <rule>") unless `condition` holds.
template <typename T>
void check_input(bool condition,
                 const std::string& field,
                 const T& value,
                 const std::string& rule) {
  if (!condition) throw InputError(detail::field_message(field, value, rule));
}

}  // namespace sepdyn

/// Always-on check of an internal invariant; failure is a sepdyn bug.
#define SEPDYN_DEMAND(condition)      \
  ((condition) ? static_cast<void>(0) \
               : ::sepdyn::detail::demand_failed(#condition, __FILE__, __LINE__))
