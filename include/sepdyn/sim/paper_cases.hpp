#pragma once
/// \file
/// The paper's cases as built-in scenarios (docs/paper-biped.md).

#include "sepdyn/model/paper_biped.hpp"
#include "sepdyn/sim/scenario.hpp"

namespace sepdyn {

/// Case 1 (`betad = 1`) or case 2 (`betad = sin(pi t)`): double support, feet at
/// x = +-sin(pi/4), start at rest with th1 = 0, th2 = 3pi/4, th3 = 5pi/4, hip PD
/// u12 = -(400 th1 + 40 th1d), u13 = +(400 th1 + 40 th1d), u23 = 0; 10 s.
Scenario paper_double_support_case(int number, const PaperBipedParameters& p = {});

/// The hip PD of cases 1-2 as a LinearFeedback on the biped's coordinates.
std::unique_ptr<Controller> paper_hip_pd(const Model& model,
                                         double kp = 400.0,
                                         double kd = 40.0,
                                         const std::string& prefix = "");

}  // namespace sepdyn
