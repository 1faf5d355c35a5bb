#include "recorded_gaps.hpp"

#include "sepdyn/contact/contact.hpp"
#include "sepdyn/dynamics/kinematics.hpp"

namespace sepdyn::test {

std::vector<std::vector<RecordedGap>> recorded_gaps(const System& system, const Trajectory& tr) {
  const Model& model = system.model();
  Data data(model);
  std::vector<std::size_t> columns;
  for (const Coordinate& c : model.coordinates()) columns.push_back(tr.column(c.name));
  std::vector<std::vector<RecordedGap>> out(tr.num_rows());
  ContactKinematics k;
  for (std::size_t row = 0; row < tr.num_rows(); ++row) {
    for (int i = 0; i < model.num_coordinates(); ++i) {
      data.q[i] = tr.at(row, columns[static_cast<std::size_t>(i)]);
      data.qd[i] = 0.0;
    }
    forward_kinematics(model, data);
    for (const Contact& c : system.contacts()) {
      contact_kinematics(model, data, c, k);
      out[row].push_back({k.gap[0], k.gap[1], c.edge_distance(k.along) >= 0.0});
    }
  }
  return out;
}

}  // namespace sepdyn::test
