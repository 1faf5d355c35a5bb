#include "sepdyn/contact/impact.hpp"

#include <cmath>

#include "schur_solve.hpp"
#include <Eigen/LU>
#include <Eigen/QR>

namespace sepdyn {

namespace {

// at or below this reciprocal condition number (or smallest pivot against the largest) the
// impact's rows are taken as redundant
constexpr double kRedundantImpact = 1e-10;

// one contact's choice in an impact
struct ImpactChoice {
  ContactMode mode;  // Stuck, Sliding or Separated (leaving: no impulse)
  int slip;
};

}  // namespace

SimultaneousImpact solve_simultaneous_impact(const std::vector<Contact>& contacts,
                                             const std::vector<ImpactRole>& roles,
                                             const ModeSet& current,
                                             const ConstrainedData& data,
                                             const MatrixN& mass,
                                             const VectorN& qd,
                                             const ContactTolerances& tol) {
  const std::size_t nc = contacts.size();
  const auto nd = static_cast<Eigen::Index>(data.dynamic.size());
  const Eigen::MatrixXd M = data.mass_dd.topLeftCorner(nd, nd);
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  // each contact's rows over the dynamic coordinates, and its arriving velocities
  std::vector<Eigen::MatrixXd> rows(nc, Eigen::MatrixXd(2, nd));
  for (std::size_t c = 0; c < nc; ++c) {
    for (Eigen::Index i = 0; i < nd; ++i) {
      rows[c].col(i) = data.contacts[c].jacobian.col(data.dynamic[static_cast<std::size_t>(i)]);
    }
  }
  // the proposal and the options of each contact
  std::vector<ImpactChoice> proposal(nc);
  std::vector<std::vector<ImpactChoice>> options(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const ContactMode mode = current.mode[c];
    if (roles[c] == ImpactRole::Apart) {
      proposal[c] = {ContactMode::Separated, 0};
      options[c] = {proposal[c]};
      continue;
    }
    proposal[c] = roles[c] == ImpactRole::Landing ? ImpactChoice{ContactMode::Stuck, 0}
                                                  : ImpactChoice{mode, current.slip[c]};
    if (!contacts[c].spec.unilateral) {
      options[c] = {proposal[c]};
      continue;
    }
    if (contacts[c].frictionless()) {
      // it cannot stick (its tangential row would duplicate a joint: a knee's stop), and which
      // way it slides makes no difference
      const int slip = current.slip[c] != 0 ? current.slip[c] : 1;
      if (proposal[c].mode == ContactMode::Stuck) proposal[c] = {ContactMode::Sliding, slip};
      options[c] = {{ContactMode::Sliding, slip}, {ContactMode::Separated, 0}};
      continue;
    }
    options[c] = {{ContactMode::Stuck, 0},
                  {ContactMode::Sliding, 1},
                  {ContactMode::Sliding, -1},
                  {ContactMode::Separated, 0}};
  }
  std::vector<std::pair<int, std::vector<ImpactChoice>>> candidates;
  std::vector<std::size_t> pick(nc, 0);
  while (true) {
    std::vector<ImpactChoice> m(nc);
    int changes = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      m[c] = options[c][pick[c]];
      changes += (m[c].mode != proposal[c].mode || m[c].slip != proposal[c].slip) ? 1 : 0;
    }
    candidates.emplace_back(changes, m);
    std::size_t c = 0;
    while (c < nc && ++pick[c] == options[c].size()) pick[c++] = 0;
    if (c == nc) break;
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  const double energy_before = 0.5 * qd.dot(mass * qd);
  // the prescribed coordinates: not among the dynamic ones
  std::vector<int> prescribed;
  for (int k = 0; k < qd.size(); ++k) {
    if (std::find(data.dynamic.begin(), data.dynamic.end(), k) == data.dynamic.end())
      prescribed.push_back(k);
  }
  const double scale = std::max(1.0, energy_before);
  SimultaneousImpact out;
  for (const auto& [changes, choice] : candidates) {
    // the active rows J, the directions W the impulses act along, and the rows' targets
    std::vector<Eigen::RowVectorXd> J, W;
    std::vector<double> target;
    for (std::size_t c = 0; c < nc; ++c) {
      const ImpactChoice& ch = choice[c];
      if (ch.mode == ContactMode::Separated) continue;
      const Vector2& v = data.contacts[c].gap_rate;
      const double normal_target =
          roles[c] == ImpactRole::Landing ? -contacts[c].spec.restitution * v[1] : 0.0;
      if (ch.mode == ContactMode::Stuck) {
        J.push_back(rows[c].row(0));
        W.push_back(rows[c].row(0));
        target.push_back(-v[0]);
      }
      J.push_back(rows[c].row(1));
      W.push_back(ch.mode == ContactMode::Sliding
                      ? Eigen::RowVectorXd(rows[c].row(1) - contacts[c].spec.friction_kinetic *
                                                                ch.slip * rows[c].row(0))
                      : Eigen::RowVectorXd(rows[c].row(1)));
      target.push_back(normal_target - v[1]);
    }
    const auto nr = static_cast<Eigen::Index>(J.size());
    Eigen::MatrixXd Jm(nr, nd), Wm(nr, nd);
    Eigen::VectorXd b(nr);
    for (Eigen::Index r = 0; r < nr; ++r) {
      Jm.row(r) = J[static_cast<std::size_t>(r)];
      Wm.row(r) = W[static_cast<std::size_t>(r)];
      b[r] = target[static_cast<std::size_t>(r)];
    }
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(nr), dv = Eigen::VectorXd::Zero(nd);
    if (nr > 0) {
      const Eigen::MatrixXd minv_wt = llt.solve(Wm.transpose());
      const Eigen::MatrixXd schur = Jm * minv_wt;
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(schur);
      if (!may_be_singular(lu, kRedundantImpact)) {
        lambda = lu.solve(b);
      } else {
        // redundant rows (a flat foot landing beside its stuck other corner): the least-norm
        // impulses that give the one motion, if the rows' targets agree (else no impulse can)
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(schur);
        cod.setThreshold(kRedundantImpact);
        lambda = cod.solve(b);
        if (!((schur * lambda - b).norm() <= 1e-9 * std::max(1.0, b.norm()))) continue;
      }
      dv = minv_wt * lambda;
    }
    // unpack and check
    std::vector<Vector2> impulse(nc, Vector2::Zero());
    bool consistent = lambda.allFinite();
    Eigen::Index r = 0;
    for (std::size_t c = 0; c < nc && consistent; ++c) {
      const ImpactChoice& ch = choice[c];
      const Vector2 after = data.contacts[c].gap_rate + rows[c] * dv;
      const double mu_s = contacts[c].spec.friction_static;
      const double mu_k = contacts[c].spec.friction_kinetic;
      const double impulse_tol = tol.force * 1e-3;  // N s: a force over a millisecond
      switch (ch.mode) {
        case ContactMode::Stuck:
          impulse[c] = Vector2(lambda[r], lambda[r + 1]);
          r += 2;
          consistent = impulse[c][1] >= -impulse_tol &&
                       std::abs(impulse[c][0]) <= mu_s * impulse[c][1] + impulse_tol;
          break;
        case ContactMode::Sliding:
          impulse[c] = Vector2(-mu_k * ch.slip * lambda[r], lambda[r]);
          ++r;
          consistent = impulse[c][1] >= -impulse_tol && ch.slip * after[0] >= -tol.velocity &&
                       ch.slip * data.contacts[c].gap_rate[0] >= -tol.velocity;
          break;
        case ContactMode::Separated:
          consistent = roles[c] == ImpactRole::Apart || after[1] >= -tol.velocity;
          break;
      }
    }
    if (!consistent) continue;
    // the energy balance of the jump: dE = drive work - dissipation, dissipation >= 0
    VectorN qd_after = qd;
    for (Eigen::Index i = 0; i < nd; ++i)
      qd_after[data.dynamic[static_cast<std::size_t>(i)]] += dv[i];
    const double energy_after = 0.5 * qd_after.dot(mass * qd_after);
    double drive_work = 0.0;
    for (const int p : prescribed) {
      double load = 0.0;
      for (Eigen::Index i = 0; i < nd; ++i)
        load += mass(p, data.dynamic[static_cast<std::size_t>(i)]) * dv[i];
      for (std::size_t c = 0; c < nc; ++c) {
        load -= data.contacts[c].jacobian(0, p) * impulse[c][0] +
                data.contacts[c].jacobian(1, p) * impulse[c][1];
      }
      drive_work += load * qd[p];
    }
    const double dissipated = drive_work - (energy_after - energy_before);
    if (dissipated < -1e-9 * scale) continue;  // an impact never makes energy
    out.found = true;
    out.modes = current;
    for (std::size_t c = 0; c < nc; ++c) {
      out.modes.mode[c] = choice[c].mode;
      out.modes.slip[c] = choice[c].slip;
    }
    out.velocity_change = dv;
    out.impulse = impulse;
    out.dissipated = std::max(0.0, dissipated);
    out.drive_work = drive_work;
    return out;
  }
  return out;
}

}  // namespace sepdyn
