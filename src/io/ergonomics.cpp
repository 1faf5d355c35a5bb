#include "sepdyn/io/ergonomics.hpp"

#include <algorithm>

#include "sepdyn/analysis/motion_sickness.hpp"

namespace sepdyn {

namespace {

// the base's heave, or null
const BaseCoordinate* base_heave(const Model& model) {
  const BaseCoordinate* heave = nullptr;
  for (const BaseCoordinate& b : model.base_coordinates()) {
    if (model.coordinates()[b.index].is_base && b.spec.axis == BaseAxis::Y) heave = &b;
  }
  return heave;
}

// the base's vertical acceleration at the samples: exact from a prescribed profile, by central
// differences of the sampled rate for a dynamic one
MotionSickness heave_motion_sickness(const Model& model,
                                     const BaseCoordinate& heave,
                                     const Trajectory& trajectory) {
  const std::vector<double> time = trajectory.series("time");
  std::vector<double> acceleration(time.size());
  if (heave.spec.mode == BaseMode::Prescribed) {
    for (std::size_t i = 0; i < time.size(); ++i)
      acceleration[i] = heave.spec.profile.sample(time[i]).acceleration;
  } else {
    const std::vector<double> rate = trajectory.series(heave.name + "d");
    const std::size_t n = time.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? i : i + 1;
      const double span = time[hi] - time[lo];
      acceleration[i] = span > 0.0 ? (rate[hi] - rate[lo]) / span : 0.0;
    }
  }
  return motion_sickness(time, acceleration, model.gravity());
}

}  // namespace

nlohmann::json motion_sickness_json(const System& system, const Trajectory& trajectory) {
  const Model& model = system.model();
  const BaseCoordinate* heave = base_heave(model);
  if (heave == nullptr || trajectory.num_rows() < 3) return nullptr;
  const MotionSickness m = heave_motion_sickness(model, *heave, trajectory);
  return {{"coordinate", heave->name},
          {"exposure_s", m.exposure},
          {"weighted_rms_m_s2", m.weighted_rms},
          {"msdv_m_s1_5", m.msdv},
          {"vomiting_incidence_percent", m.vomiting_incidence},
          {"mean_abs_acceleration_m_s2", m.mean_abs_acceleration},
          {"mean_frequency_rad_s", m.mean_frequency},
          {"incidence_2h_percent", m.incidence_2h},
          {"definition",
           "ISO 2631-1: msdv = sqrt(integral a_w^2 dt), a_w the base's vertical acceleration "
           "weighted by W_f; vomiting_incidence = msdv / 3 (Annex D). O'Hanlon and McCauley: "
           "incidence_2h = 100 Phi((log10(a / g) - mu) / 0.4), mu = -0.819 + 2.32 "
           "log10(w)^2, a the mean absolute acceleration, w from its zero up-crossings"}};
}

nlohmann::json motion_induced_interruptions_json(const System& system,
                                                 const Trajectory& trajectory) {
  const Model& model = system.model();
  bool deck = false;
  for (const BaseCoordinate& b : model.base_coordinates())
    deck = deck || (model.coordinates()[b.index].is_base && b.spec.axis != BaseAxis::Spin);
  const auto& names = trajectory.names();
  if (!deck || std::find(names.begin(), names.end(), "tipping_margin") == names.end() ||
      trajectory.num_rows() < 2)
    return nullptr;
  const std::vector<double> time = trajectory.series("time");
  const std::vector<double> margin = trajectory.series("tipping_margin");
  nlohmann::json times = nlohmann::json::array();
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (!(margin[i - 1] >= 0.0 && margin[i] < 0.0)) continue;
    times.push_back(time[i - 1] +
                    (time[i] - time[i - 1]) * margin[i - 1] / (margin[i - 1] - margin[i]));
  }
  const double minutes = (time.back() - time.front()) / 60.0;
  return {{"count", times.size()},
          {"per_minute", minutes > 0.0 ? static_cast<double>(times.size()) / minutes : 0.0},
          {"times_s", times},
          {"definition",
           "Graham's tipping criterion: the deck's specific force f = g - a under the centre "
           "of mass, in the surface's frame, tips a rigid stance when f_t / f_n reaches "
           "(com_along - edge) / height for an edge of the stance (every base contact); an "
           "interruption is tipping_margin, the nearer of the two less the ratio, falling "
           "through zero"}};
}

nlohmann::json motion_sickness_dose_json(const System& system, const Trajectory& trajectory) {
  const Model& model = system.model();
  const BaseCoordinate* heave = base_heave(model);
  if (heave == nullptr || trajectory.num_rows() < 3) return nullptr;
  const MotionSickness m = heave_motion_sickness(model, *heave, trajectory);
  return {{"time", m.dose_time}, {"msdv", m.dose}};
}

}  // namespace sepdyn
