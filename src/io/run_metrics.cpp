#include "sepdyn/io/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sepdyn/contact/contact.hpp"

namespace sepdyn {

ContactLoading contact_loading(const Trajectory& tr, const std::string& contact) {
  const std::size_t shear = tr.column(contact + ".shear"), normal = tr.column(contact + ".normal"),
                    mode = tr.column(contact + ".mode");
  ContactLoading out;
  out.min_normal = std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < tr.num_rows(); ++r) {
    const double n = tr.at(r, normal);
    out.min_normal = std::min(out.min_normal, n);
    if (n > 0.0 && tr.at(r, mode) == static_cast<double>(ContactMode::Stuck)) {
      out.friction_needed = std::max(out.friction_needed, std::abs(tr.at(r, shear)) / n);
      out.stuck = true;
    }
  }
  return out;
}

double largest_energy_residual(const Trajectory& tr) {
  const std::size_t c = tr.column("energy_residual");
  double residual = 0.0;
  for (std::size_t r = 0; r < tr.num_rows(); ++r)
    residual = std::max(residual, std::abs(tr.at(r, c)));
  return residual;
}

double peak_value(const std::vector<double>& series) {
  double peak = 0.0;
  for (const double x : series)
    if (std::abs(x) > std::abs(peak)) peak = x;
  return peak;
}

double largest_excursion(const std::vector<double>& series) {
  double most = 0.0;
  for (const double x : series) most = std::max(most, std::abs(x - series.front()));
  return most;
}

}  // namespace sepdyn
