#pragma once
/// \file
/// The ergonomic outputs of a run on a moving deck, for summary.json and the report
/// (docs/deck.md).

#include <nlohmann/json.hpp>

#include "sepdyn/sim/system.hpp"
#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn {

/// Motion sickness from the base's vertical acceleration (analysis/motion_sickness.hpp): null
/// when the base has no `y` coordinate. A prescribed `y` gives its acceleration from its profile
/// exactly; a dynamic one from its sampled rate by central differences.
nlohmann::json motion_sickness_json(const System& system, const Trajectory& trajectory);

/// The dose as it builds over the run (MotionSickness::dose), for the report's figure:
/// {"time": [...], "msdv": [...]}, or null as motion_sickness_json.
nlohmann::json motion_sickness_dose_json(const System& system, const Trajectory& trajectory);

/// Motion-induced interruptions by Graham's tipping criterion (the `tipping_margin` column,
/// docs/deck.md): every time the margin falls through zero, by linear interpolation between
/// samples, their count and rate per minute. Null without the column, or on a base that does not
/// move in the plane (no x, y or tilt coordinate).
nlohmann::json motion_induced_interruptions_json(const System& system,
                                                 const Trajectory& trajectory);

}  // namespace sepdyn
