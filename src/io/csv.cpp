#include "sepdyn/io/csv.hpp"

#include <fstream>
#include <ostream>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

void write_csv(const Trajectory& trajectory, std::ostream& out) {
  const auto& names = trajectory.names();
  for (std::size_t c = 0; c < names.size(); ++c) out << (c ? "," : "") << names[c];
  out << '\n';
  out.precision(12);
  for (std::size_t r = 0; r < trajectory.num_rows(); ++r) {
    for (std::size_t c = 0; c < names.size(); ++c) out << (c ? "," : "") << trajectory.at(r, c);
    out << '\n';
  }
}

void write_csv(const Trajectory& trajectory, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError("output file '" + path + "': cannot be opened for writing");
  write_csv(trajectory, out);
  if (!out) throw InputError("output file '" + path + "': write failed");
}

}  // namespace sepdyn
