#pragma once
// The gaps of every contact at a recorded sample, recomputed from the sample's coordinates (the
// CSV holds only the normal gap; where along its surface a point is needs the tangential one).

#include <vector>

#include "sepdyn/sim/system.hpp"
#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn::test {

struct RecordedGap {
  double tangential = 0.0;    ///< m along the surface from its contact point
  double normal = 0.0;        ///< m, positive on the surface's side
  bool over_surface = false;  ///< between the surface's ends
};

/// gaps[row][contact] for every row of `tr`, a run of `system`.
std::vector<std::vector<RecordedGap>> recorded_gaps(const System& system, const Trajectory& tr);

}  // namespace sepdyn::test
