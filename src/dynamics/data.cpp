#include "sepdyn/dynamics/data.hpp"

namespace sepdyn {

Data::Data(const Model& model) : num_coordinates(model.num_coordinates()) {
  const int n = num_coordinates;
  q = VectorN::Zero(n);
  qd = VectorN::Zero(n);
  bodies.resize(model.bodies().size());
  for (auto& b : bodies) {
    b.origin_jacobian = Matrix2N::Zero(2, n);
    b.com_jacobian = Matrix2N::Zero(2, n);
  }
  mass_matrix = MatrixN::Zero(n, n);
  bias = VectorN::Zero(n);
}

}  // namespace sepdyn
