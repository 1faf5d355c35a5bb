#include "sepdyn/io/strategy.hpp"

#include <algorithm>
#include <cmath>

namespace sepdyn {
namespace {

bool has(const Trajectory& tr, const std::string& name) {
  return std::find(tr.names().begin(), tr.names().end(), name) != tr.names().end();
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

nlohmann::json balance_strategy(const Trajectory& tr) {
  std::string prefix;
  bool found = false;
  for (const std::string& n : tr.names()) {
    if (!ends_with(n, "ankle_torque")) continue;
    prefix = n.substr(0, n.size() - std::string("ankle_torque").size());
    found = has(tr, prefix + "hip_torque");
    if (found) break;
  }
  if (!found || !has(tr, "com_along") || tr.num_rows() < 2) return nullptr;
  std::string cop = "cop_x";
  int feet = 0;
  for (const std::string& n : tr.names()) {
    if (ends_with(n, ".cop_margin")) {
      ++feet;
      if (feet == 1) cop = n.substr(0, n.size() - std::string("_margin").size());
    }
  }
  if (feet > 1) cop = "cop_x";
  const std::size_t ankle = tr.column(prefix + "ankle_torque"),
                    hip = tr.column(prefix + "hip_torque");
  const std::size_t p = tr.column(cop), c = tr.column("com_along");
  double sum_ankle = 0.0, sum_hip = 0.0;
  double n = 0.0, mp = 0.0, mc = 0.0;
  double lo_p = INFINITY, hi_p = -INFINITY, lo_c = INFINITY, hi_c = -INFINITY;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    sum_ankle += std::abs(tr.at(i, ankle) - tr.at(0, ankle));
    sum_hip += std::abs(tr.at(i, hip) - tr.at(0, hip));
    const double vp = tr.at(i, p), vc = tr.at(i, c);
    if (!std::isfinite(vp) || !std::isfinite(vc)) continue;  // unloaded: no centre of pressure
    n += 1.0;
    mp += vp;
    mc += vc;
    lo_p = std::min(lo_p, vp);
    hi_p = std::max(hi_p, vp);
    lo_c = std::min(lo_c, vc);
    hi_c = std::max(hi_c, vc);
  }
  mp /= n;
  mc /= n;
  double cpc = 0.0, cpp = 0.0, ccc = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double vp = tr.at(i, p), vc = tr.at(i, c);
    if (!std::isfinite(vp) || !std::isfinite(vc)) continue;
    cpc += (vp - mp) * (vc - mc);
    cpp += (vp - mp) * (vp - mp);
    ccc += (vc - mc) * (vc - mc);
  }
  const double total = sum_ankle + sum_hip;
  auto or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  return {{"ankle_actuator", prefix + "ankle_torque"},
          {"hip_actuator", prefix + "hip_torque"},
          {"ankle_share", or_null(sum_ankle / total)},
          {"hip_share", or_null(sum_hip / total)},
          {"centre_of_pressure", cop},
          {"cop_excursion_m", or_null(hi_p - lo_p)},
          {"com_excursion_m", or_null(hi_c - lo_c)},
          {"cop_com_slope", or_null(cpc / ccc)},
          {"cop_com_correlation", or_null(cpc / std::sqrt(cpp * ccc))}};
}

}  // namespace sepdyn
