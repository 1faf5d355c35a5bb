#pragma once
/// \file
/// The analyses as JSON (analysis.json, and the reports' data): analysis/ computes, io/ writes.

#include <nlohmann/json.hpp>

#include "sepdyn/analysis/basin.hpp"
#include "sepdyn/analysis/floquet.hpp"
#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/analysis/stability.hpp"
#include "sepdyn/analysis/stability_along.hpp"
#include "sepdyn/analysis/stability_chart.hpp"

namespace sepdyn {

/// The equilibrium (coordinates, support forces, centre of pressure, inputs), the linearisation
/// (A, B, C, D and the output names), the eigenvalues and the stability figures.
nlohmann::json analysis_json(const Scenario& scenario,
                             const Equilibrium& eq,
                             const Linearization& lin,
                             const Stability& st);

nlohmann::json floquet_json(const Floquet& f);

nlohmann::json lyapunov_json(const LyapunovEstimate& e);

/// The map's axes and cells, with the Lyapunov estimate's trace on its plane (may be empty).
nlohmann::json basin_json(const BasinMap& map, const std::vector<std::array<double, 2>>& trace);

/// The eigenvalues along the axis, the leading real part and the crossings.
nlohmann::json stability_along_json(const StabilityAlong& along);

/// The chart's axes, its counts and every cell's rightmost root.
nlohmann::json stability_chart_json(const StabilityChart& chart);

/// A matrix as an array of rows.
nlohmann::json matrix_json(const Eigen::MatrixXd& m);

}  // namespace sepdyn
