#include "sepdyn/dynamics/dynamics.hpp"

#include "../common/fixed_size.hpp"

namespace sepdyn {

namespace {

// M's strictly upper triangle from its lower one, at a compile-time size (unrolled)
template <int N>
void mirror_lower(MatrixN& M) {
  Eigen::Map<Eigen::Matrix<double, N, N>> m(M.data(), M.rows(), M.cols());
  for (int c = 0; c < m.cols(); ++c) {
    for (int r = c + 1; r < m.rows(); ++r) m(c, r) = m(r, c);
  }
}

}  // namespace

const MatrixN& mass_matrix(const Model& model, Data& data) {
  MatrixN& M = data.mass_matrix;
  M = model.constant_mass();
  const auto n = M.rows();
  double* lower = M.data();  // M(r, c) = lower[r + n c]; the lower triangle, mirrored at the end
  const auto& bodies = model.bodies();
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    // m J^T J over the pairs of columns that change with q (the others are zero or in
    // constant_mass), from a list of offsets made once with the model: loops over the
    // dependencies cost more in index arithmetic than in products
    const double* J = data.bodies[b].com_jacobian.data();
    const double m = body.mass;
    for (const MassPair& p : body.mass_pairs) {
      lower[p.entry] += m * (J[p.column_i] * J[p.column_j] + J[p.column_i + 1] * J[p.column_j + 1]);
    }
  }
  detail::with_size(static_cast<int>(n), [&](auto N) { mirror_lower<decltype(N)::value>(M); });
  if (model.has_spin()) {
    M(model.spin_index(), model.spin_index()) += spin_moment_of_inertia(model, data);
  }
  return M;
}

const VectorN& bias_forces(const Model& model, Data& data) {
  VectorN& h = data.bias;
  h.setZero();
  const auto& bodies = model.bodies();
  const double g = model.gravity();
  const bool spin = model.has_spin();
  const double betad = spin ? data.qd[model.spin_index()] : 0.0;
  double spin_row = 0.0;
  const bool turning = model.has_turning_frame();
  const double v = model.turning_frame().speed;
  const double psid = turning ? model.turning_frame().rate(data.q) : 0.0;
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const double m = bodies[b].mass;
    const BodyKinematics& k = data.bodies[b];
    // generalized force of m (Jdot qd) + gravity - centrifugal, through J^T
    Vector2 w = m * k.com_bias;
    w.y() += m * g;
    // a turning frame: its centripetal acceleration v psid, less the centrifugal psid^2 x
    if (turning) w.x() += m * (v * psid - psid * psid * k.com.x());
    if (spin) {
      const double rho = model.spin_radius() + k.com.x();
      w.x() -= m * betad * betad * rho;
      spin_row += 2.0 * betad * m * rho * k.com_velocity.x();
    }
    for (const int i : bodies[b].dependencies) h[i] += k.com_jacobian.col(i).dot(w);
  }
  if (spin) h[model.spin_index()] += spin_row;
  for (const BaseCoordinate& c : model.base_coordinates()) {
    h[c.index] += c.spec.damping * data.qd[c.index] + c.spec.stiffness * data.q[c.index];
  }
  return h;
}

double kinetic_energy(const Model& model, const Data& data) {
  double T = 0.0;
  const auto& bodies = model.bodies();
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const BodyKinematics& k = data.bodies[b];
    T += 0.5 * bodies[b].mass * k.com_velocity.squaredNorm() +
         0.5 * bodies[b].inertia * k.omega * k.omega;
  }
  for (const BaseCoordinate& c : model.base_coordinates()) {
    const double v = data.qd[c.index];
    T += 0.5 * c.spec.inertia * v * v;
  }
  if (model.has_spin()) {
    const double betad = data.qd[model.spin_index()];
    T += 0.5 * spin_moment_of_inertia(model, data) * betad * betad;
  }
  return T;
}

double potential_energy(const Model& model, const Data& data) {
  double V = 0.0;
  const auto& bodies = model.bodies();
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    V += bodies[b].mass * model.gravity() * data.bodies[b].com.y();
  }
  for (const BaseCoordinate& c : model.base_coordinates()) {
    const double x = data.q[c.index];
    V += 0.5 * c.spec.stiffness * x * x;
  }
  return V;
}

Vector2 centre_of_mass(const Model& model, const Data& data) {
  Vector2 c = Vector2::Zero();
  double mass = 0.0;
  const auto& bodies = model.bodies();
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    c += bodies[b].mass * data.bodies[b].com;
    mass += bodies[b].mass;
  }
  return mass > 0.0 ? Vector2(c / mass) : c;
}

Vector2 centre_of_mass_velocity(const Model& model, const Data& data) {
  Vector2 v = Vector2::Zero();
  double mass = 0.0;
  const auto& bodies = model.bodies();
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    v += bodies[b].mass * data.bodies[b].com_velocity;
    mass += bodies[b].mass;
  }
  return mass > 0.0 ? Vector2(v / mass) : v;
}

double spin_moment_of_inertia(const Model& model, const Data& data) {
  double inertia = 0.0;
  const auto& bodies = model.bodies();
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const double rho = model.spin_radius() + data.bodies[b].com.x();
    inertia += bodies[b].mass * rho * rho + bodies[b].inertia_vertical;
  }
  return inertia;
}

double spin_angular_momentum(const Model& model, const Data& data) {
  if (!model.has_spin()) return 0.0;
  const int k = model.spin_index();
  const double platform = model.base_coordinates()[model.coordinates()[k].base].spec.inertia;
  return (platform + spin_moment_of_inertia(model, data)) * data.qd[k];
}

}  // namespace sepdyn
