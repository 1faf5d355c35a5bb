#pragma once
/// \file
/// A scenario: everything one run needs (the system, its initial state, the run's settings).

#include <memory>
#include <string>

#include "sepdyn/sim/simulate.hpp"

namespace sepdyn {

struct Scenario {
  std::string name;
  std::string description;
  /// Shared, not owned: the system is immutable while it runs, and a sweep's worker keeps one
  /// for every run that changes only the start (its initial state).
  std::shared_ptr<const System> system;
  Eigen::VectorXd q0;   ///< every coordinate at start_time (prescribed ones are overwritten)
  Eigen::VectorXd qd0;  ///< every rate at start_time
  SimulationOptions simulation;

  /// The system's state vector at start_time.
  Eigen::VectorXd initial_state() const { return system->make_state(q0, qd0); }
};

/// Runs a scenario.
inline SimulationResult run(const Scenario& s, const ProgressFn& progress = {}) {
  return simulate(*s.system, s.initial_state(), s.simulation, progress);
}

}  // namespace sepdyn
