#pragma once
/// \file
/// The report's animation frames as the text of one JSON object, written directly (no JSON
/// values built: it was a third of a whole run's output time). At most 250 frames, evenly
/// spaced; positions to 1 mm, forces to 0.1 N, angles to 1e-5 rad. Members:
/// - time[k]; segments[k]: [[x, y], [x, y], body] in the base frame; forces[k]: [[x, y] at the
///   contact, [fx, fy]]; com[k]: [x, y]; cop[k]: x on the surface, or null when separated;
/// - base[k]: [x, y, tilt, spin or null], the base frame's pose in the plane of motion and the
///   plane's spin about the vertical axis (the page's world view);
/// - bodies (names), centre, scale (pixels per metre), force_scale (metres per newton),
///   frame_interval (s), spin_radius (m).

#include <string>

#include "sepdyn/sim/system.hpp"
#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn {

std::string animation_text(const System& system, const Trajectory& trajectory);

}  // namespace sepdyn
