#include "sepdyn/io/csv.hpp"

#include <fstream>
#include <ostream>
#include <string>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

namespace {

// A header field as RFC 4180 has it: quoted (with its quotes doubled) when it holds a comma, a
// quote or a line break, as it may in a name from a scenario file.
std::string csv_field(const std::string& name) {
  if (name.find_first_of(",\"\r\n") == std::string::npos) return name;
  std::string out = "\"";
  for (const char c : name) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void write_csv(const Trajectory& trajectory, std::ostream& out) {
  const auto& names = trajectory.names();
  for (std::size_t c = 0; c < names.size(); ++c) out << (c ? "," : "") << csv_field(names[c]);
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
