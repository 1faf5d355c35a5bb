#pragma once
// Private: what the readers of a scenario's parts share (scenario_reader.cpp, profile_reader.cpp).

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "yaml_reader.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/contact/contact.hpp"
#include "sepdyn/io/scenario_spec.hpp"
#include "sepdyn/model/floating_board.hpp"
#include "sepdyn/model/motion_profile.hpp"
#include "sepdyn/model/sea_spectrum.hpp"

namespace sepdyn::io {

// read_scenario_spec of a parsed document (the overrides are applied to it)
ScenarioSpec read_scenario_document(DocPtr root,
                                    const std::string& source,
                                    const std::vector<std::string>& overrides);

// What reading a scenario collects beside its fields.
struct ReadContext {
  std::string directory;  // for relative table files
  double disturbance_period = 0.0;
  std::vector<ContactSpec> model_contacts;  // contacts a built-in model supplies
  std::vector<std::string> warnings;        // accepted, but worth saying (ScenarioSpec::warnings)
  std::optional<FloatSpec> floating;        // a root joint's `floats:` (docs/surf.md)
  std::string floating_where;
  // the float's sea for a gravity: at the point (elevation, slope), then under the board
  std::function<std::array<MotionProfile, 4>(double gravity)> floating_sea;
};

// wraps a lookup so that its InputError carries the file and line
template <typename F>
auto located(const Reader& r, const std::string& key, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError(r.where(key) + ": " + e.what());
  }
}

inline bool positive(double v) {
  return v > 0.0;
}
inline bool non_negative(double v) {
  return v >= 0.0;
}

// A sea's map {hs, tp, gamma, components, seed, band} (docs/deck.md); its keys are the caller's
// to check.
SeaState read_sea(const Reader& r, ReadContext& ctx);

// A `profile:` map (docs/scenarios.md, "Profiles").
MotionProfile read_profile(const Reader& r, ReadContext& ctx);

}  // namespace sepdyn::io
