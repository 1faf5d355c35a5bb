#pragma once
/// \file
/// Simulated basin of attraction: the equilibrium perturbed over a grid of two initial offsets
/// (a coordinate, a rate), each start simulated with the full nonlinear model and classified by
/// how it ends. Losing a contact (a lift-off, or a negative normal force on a bilateral contact)
/// is the fall; a start is recovered when it keeps every contact and returns to the equilibrium.

#include <array>
#include <string>
#include <vector>

#include "sepdyn/analysis/lyapunov.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace sepdyn {

/// One axis: the initial offset of a coordinate from the equilibrium ("q.NAME", rad or m), the
/// initial rate of a coordinate ("qd.NAME", rad/s or m/s), or a push: an impulse at a model
/// point along the base frame's x or y ("push.POINT.x", N s), over [min, max] in `count`
/// values. The other dynamic coordinates (and rates) move least, in the minimum-norm sense, to
/// keep the contacts; a push is taken with the contacts holding (their impulses react it).
struct BasinAxis {
  enum class Kind { Coordinate, Rate, Push };
  Kind kind = Kind::Coordinate;
  int coordinate = -1;  ///< Coordinate, Rate
  std::string point;    ///< Push: the model point
  int direction = 0;    ///< Push: 0 along the base frame's x, 1 along y
  std::string label;    ///< "q.NAME", "qd.NAME" or "push.POINT.x"
  std::string unit;     ///< "rad", "m", "rad/s", "m/s" or "N s"
  double min = 0.0, max = 0.0;
  int count = 0;
  double value(int i) const { return count > 1 ? min + (max - min) * i / (count - 1) : min; }
};

/// Parses "q.NAME=MIN:MAX:COUNT", "qd.NAME=MIN:MAX:COUNT" (NAME a dynamic coordinate) or
/// "push.POINT.x=MIN:MAX:COUNT" (or .y; POINT a model point), COUNT >= 2. InputError names
/// `field`, the value and what is expected.
BasinAxis parse_basin_axis(const System& system, const std::string& field, const std::string& spec);

/// Axes when none are given: the dynamic coordinate that moves most freely in the contact mode
/// (largest |N' e_i|, the last on ties) and its rate, each over 8 times the Lyapunov estimate's
/// reach along it (+-0.2 and +-1 without an estimate), 21 values each.
std::array<BasinAxis, 2> default_basin_axes(const MinimalChart& chart,
                                            const LyapunovEstimate* lyapunov);

enum class BasinOutcome {
  Recovered,     ///< kept every contact and returned to the equilibrium
  LostContact,   ///< a contact lifted off (or its normal force went negative): the fall
  Slipped,       ///< a stuck contact reached its friction cone
  LiftsAtStart,  ///< the start's modes cannot hold: a contact would pull, and lifts off at once
  SlipsAtStart,  ///< the start's modes cannot hold: a stuck contact is outside its cone, and slips
  NotSettled,    ///< kept every contact but had not returned by the horizon
  Failed,        ///< the simulation failed
  Infeasible,    ///< no start keeps the contacts with these offsets
};
const char* to_string(BasinOutcome outcome);

struct BasinCell {
  double x = 0.0, y = 0.0;  ///< the axes' values
  BasinOutcome outcome = BasinOutcome::Failed;
  double time = 0.0;        ///< of the fall, slip or failure; the horizon otherwise, s
  double level = 0.0;       ///< V(z) = z' P z at the start (NaN without a Lyapunov estimate)
  double final_norm = 0.0;  ///< |z| at the end of the run
  std::string error;        ///< why a Failed run failed
};

struct BasinOptions {
  /// simulated time per start, s (0: twice the predicted settling time, within [1, 60] s)
  double horizon = 0.0;
  double tolerance = 0.05;  ///< recovered: |z(end)| <= tolerance |z(0)| + 1e-6
  int threads = 0;          ///< 0: one per hardware thread
};

struct BasinMap {
  BasinAxis x, y;
  double horizon = 0.0, tolerance = 0.0;
  std::vector<BasinCell> cells;  ///< x fastest, then y
  double wall_time = 0.0;        ///< s
};

/// The state (every coordinate and rate) of the equilibrium perturbed by a on `x` and b on `y`.
/// Returns false if the contacts cannot hold with those offsets.
bool perturbed_state(const MinimalChart& chart,
                     const BasinAxis& x,
                     const BasinAxis& y,
                     double a,
                     double b,
                     Eigen::VectorXd& q,
                     Eigen::VectorXd& qd);

/// Simulates every start of the grid (in parallel) with the scenario's integrator settings.
/// `lyapunov` (may be null) gives each cell its level V(z0). `predicted_settling` (s, may be
/// inf) sets the default horizon. `progress` gets (cells done, cells).
BasinMap basin_map(const Scenario& scenario,
                   const MinimalChart& chart,
                   const BasinAxis& x,
                   const BasinAxis& y,
                   const LyapunovEstimate* lyapunov,
                   double predicted_settling,
                   const BasinOptions& options = {},
                   const ProgressFn& progress = {});

/// The trace of the Lyapunov estimate's boundary {V = c} on the map's plane: the (a, b) where
/// V(z(perturbed_state(a, b))) = c along `points` directions from the origin.
std::vector<std::array<double, 2>> level_set_trace(const MinimalChart& chart,
                                                   const LyapunovEstimate& estimate,
                                                   const BasinAxis& x,
                                                   const BasinAxis& y,
                                                   int points = 120);

}  // namespace sepdyn
