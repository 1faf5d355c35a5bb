#include "sepdyn/analysis/stability_along.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <limits>

#include "sepdyn/analysis/equilibrium.hpp"
#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/common/error.hpp"

namespace sepdyn {

namespace {

struct Sample {
  bool ok = false;
  Eigen::VectorXd q;  // the equilibrium
  Eigen::VectorXcd eigenvalues;
  std::string failure;
  // the eigenvalue of largest real part
  std::complex<double> leading() const {
    Eigen::Index k = 0;
    eigenvalues.real().maxCoeff(&k);
    return eigenvalues[k];
  }
  // a real part above round-off: an undamped system's pair on the axis (real part 0 to
  // round-off) is not unstable, so that its boundary is found
  bool unstable() const {
    const std::complex<double> lead = leading();
    return lead.real() > kMarginal * std::max(1.0, std::abs(lead));
  }
  static constexpr double kMarginal = 1e-9;
};

// the equilibrium at `value`, searched from `start` (a neighbouring value's; empty: the
// scenario's initial state), so that the branch the first value found is followed
Sample sample_at(const ScenarioAt& scenario_at,
                 double value,
                 double time,
                 const Eigen::VectorXd& start) {
  Sample s;
  try {
    Scenario scenario = scenario_at(value);
    if (start.size() == scenario.q0.size()) scenario.q0 = start;
    const Equilibrium eq = find_equilibrium(scenario, time);
    s.q = eq.q;
    s.eigenvalues = linearize(scenario, eq, time, {}).eigenvalues;
    s.ok = s.eigenvalues.size() > 0;
    if (!s.ok) s.failure = "no coordinate to linearise";
  } catch (const SimulationError& e) {
    s.failure = e.what();
  }
  return s;
}

}  // namespace

StabilityAlong stability_along(const ScenarioAt& scenario_at,
                               const ParameterAxis& axis,
                               double time,
                               double relative_tolerance) {
  StabilityAlong out;
  out.axis = axis;
  out.values = axis.values();
  std::vector<Sample> samples;
  Eigen::VectorXd start;
  for (const double v : out.values) {
    samples.push_back(sample_at(scenario_at, v, time, start));
    if (samples.back().ok) start = samples.back().q;
    const Sample& s = samples.back();
    out.eigenvalues.push_back(s.ok ? s.eigenvalues : Eigen::VectorXcd());
    out.leading_real_part.push_back(s.ok ? s.leading().real()
                                         : std::numeric_limits<double>::quiet_NaN());
    out.failures.push_back(s.failure);
  }
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    if (!samples[i].ok || !samples[i + 1].ok) continue;
    double a = out.values[i], b = out.values[i + 1];
    Sample at_a = samples[i], at_b = samples[i + 1];
    if (at_a.unstable() == at_b.unstable()) continue;
    const bool stabilising = at_a.unstable() == (a < b);  // stable at the larger value
    // bisection keeps the bracket [a, b] with the change inside it
    for (int k = 0; k < 200; ++k) {
      const double scale = std::max({std::abs(a), std::abs(b), 1e-12});
      if (std::abs(b - a) <= relative_tolerance * scale) break;
      const double m = 0.5 * (a + b);
      const Sample s = sample_at(scenario_at, m, time, at_b.q);
      if (!s.ok) break;  // the equilibrium ends inside the bracket: keep what is known
      if (s.unstable() == at_a.unstable()) {
        a = m;
        at_a = s;
      } else {
        b = m;
        at_b = s;
      }
    }
    StabilityCrossing c;
    c.value = 0.5 * (a + b);
    // the unstable side's leading eigenvalue: a pair crosses with a non-zero imaginary part, a
    // real eigenvalue through zero has none (an undamped pair that splits into two real roots
    // at zero is a divergence)
    const std::complex<double> lead = (at_a.unstable() ? at_a : at_b).leading();
    const bool pair = std::abs(lead.imag()) > 1e-6 * std::max(1.0, std::abs(lead));
    c.kind = pair ? "flutter" : "divergence";
    c.frequency = pair ? std::abs(lead.imag()) : 0.0;
    c.stabilising = stabilising;
    out.crossings.push_back(c);
  }
  return out;
}

}  // namespace sepdyn
