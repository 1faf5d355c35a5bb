#pragma once
/// \file
/// Which balance strategy a response used (docs/human.md): the shares of the ankle's and the
/// hip's torque, and how the centre of pressure followed the centre of mass.

#include <nlohmann/json.hpp>

#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn {

/// For a trajectory with actuator columns `<prefix>ankle_torque` and `<prefix>hip_torque` (the
/// human built-ins) and the balance columns: each torque's change from the start, averaged in
/// absolute value, as shares of their sum; the excursions (max - min) of the centre of pressure
/// (the one foot's, else cop_x) and of the centre of mass along the base (com_along); and the
/// least-squares slope and the correlation of the one on the other. Null otherwise.
nlohmann::json balance_strategy(const Trajectory& trajectory);

}  // namespace sepdyn
