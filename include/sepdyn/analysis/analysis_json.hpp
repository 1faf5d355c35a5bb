#pragma once
/// \file
/// The analysis as JSON (analysis.json, and the report's data).

#include <nlohmann/json.hpp>

#include "sepdyn/analysis/basin.hpp"
#include "sepdyn/analysis/floquet.hpp"
#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/analysis/stability.hpp"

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

/// A matrix as an array of rows.
nlohmann::json matrix_json(const Eigen::MatrixXd& m);

}  // namespace sepdyn
