#include "sepdyn/io/report_animation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "sepdyn/contact/contact.hpp"
#include "sepdyn/dynamics/kinematics.hpp"

namespace sepdyn {
namespace {

constexpr std::size_t kMaxFrames = 250;

// JSON text appended piece by piece. A number is rounded to `decimals` places and printed from
// its integer count of those places: the value to_chars would print for the rounded double (its
// nearest), at a fraction of the cost; no "-0".
class Text {
 public:
  explicit Text(std::string& out) : out_(out) {}
  void number(double v, int decimals) {
    static constexpr long long kIntPow10[] = {
        1,        10,        100,        1000,        10000,        100000,       1000000,
        10000000, 100000000, 1000000000, 10000000000, 100000000000, 1000000000000};
    if (!std::isfinite(v)) {
      out_ += "null";
      return;
    }
    const auto d = static_cast<std::size_t>(decimals);
    const auto scale = static_cast<double>(kIntPow10[d]);  // exact
    const double count = std::round(v * scale);
    char text[40];
    if (!(std::abs(count) < 1e15)) {  // beyond the exact integers' digits: the shortest form
      out_.append(text, std::to_chars(text, text + sizeof text, count / scale + 0.0).ptr);
      return;
    }
    long long k = static_cast<long long>(count);
    if (k < 0) {
      out_ += '-';
      k = -k;
    }
    out_.append(text, std::to_chars(text, text + sizeof text, k / kIntPow10[d]).ptr);
    long long fraction = k % kIntPow10[d];
    if (fraction == 0) return;
    std::size_t places = d;
    while (fraction % 10 == 0) {  // trailing zeros dropped
      fraction /= 10;
      --places;
    }
    char* const end = text + places;
    for (char* c = end; c != text; fraction /= 10) *--c = static_cast<char>('0' + fraction % 10);
    out_ += '.';
    out_.append(text, end);
  }
  void point(const Vector2& p, int decimals = 3) {
    out_ += '[';
    number(p.x(), decimals);
    out_ += ',';
    number(p.y(), decimals);
    out_ += ']';
  }
  void raw(std::string_view s) { out_ += s; }
  void separator(bool first) {
    if (!first) out_ += ',';
  }

 private:
  std::string& out_;
};

}  // namespace

std::string animation_text(const System& system, const Trajectory& tr) {
  const Model& model = system.model();
  const std::size_t rows = tr.num_rows();
  const std::size_t stride = std::max<std::size_t>(1, (rows + kMaxFrames - 1) / kMaxFrames);
  const bool has_cop = std::find(tr.names().begin(), tr.names().end(), "cop_x") != tr.names().end();
  const std::size_t com_x = tr.column("com_x"), com_y = tr.column("com_y");
  const std::size_t cop_x = has_cop ? tr.column("cop_x") : 0;
  std::vector<std::pair<std::size_t, std::size_t>> force_columns;  // (shear, normal) per contact
  for (const Contact& c : system.contacts())
    force_columns.emplace_back(tr.column(c.spec.name + ".shear"),
                               tr.column(c.spec.name + ".normal"));

  // one array per member, filled frame by frame, joined at the end
  std::string time, segments, forces, coms, cops, bases;
  Text t(time), s(segments), f(forces), m(coms), p(cops), b(bases);
  Data data(model);
  ContactKinematics ck;
  double xmin = INFINITY, xmax = -INFINITY, ymax = 0.0, fmax = 0.0, t0 = 0.0, t1 = 0.0;
  std::size_t frames = 0;
  const int n = model.num_coordinates();
  Eigen::VectorXd q(n), qd = Eigen::VectorXd::Zero(n);
  for (std::size_t r = 0; r < rows; r += stride, ++frames) {
    const bool first = frames == 0;
    for (int k = 0; k < n; ++k) q[k] = tr.at(r, 1 + static_cast<std::size_t>(k));
    forward_kinematics(model, data, q, qd);
    const Matrix2 R = base_rotation(data);
    const Vector2 o = data.bodies[0].origin;
    const auto in_base = [&](const Vector2& x) { return Vector2(R.transpose() * (x - o)); };
    // the bodies: a segment from each body's origin to each of its points (or its centre of mass)
    s.separator(first);
    s.raw("[");
    bool first_segment = true;
    for (std::size_t body = 1; body < model.bodies().size(); ++body) {
      const Vector2 origin = in_base(data.bodies[body].origin);
      const auto segment = [&](const Vector2& end) {
        s.separator(first_segment);
        first_segment = false;
        s.raw("[");
        s.point(origin);
        s.raw(",");
        s.point(end);
        s.raw(",");
        s.number(static_cast<double>(body), 0);
        s.raw("]");
        xmin = std::min({xmin, origin.x(), end.x()});
        xmax = std::max({xmax, origin.x(), end.x()});
        ymax = std::max({ymax, origin.y(), end.y()});
      };
      bool any = false;
      for (const Point& pt : model.points()) {
        if (pt.body != static_cast<int>(body)) continue;
        segment(in_base(point_position(data, pt.body, pt.local)));
        any = true;
      }
      if (!any) segment(in_base(data.bodies[body].com));
    }
    s.raw("]");
    // the support forces at the contact points
    f.separator(first);
    f.raw("[");
    for (std::size_t c = 0; c < system.contacts().size(); ++c) {
      const Contact& contact = system.contacts()[c];
      contact_kinematics(model, data, contact, ck);
      const Vector2 at =
          contact.spec.base_point + ck.gap[0] * contact.tangent + ck.gap[1] * contact.normal;
      const Vector2 force = tr.at(r, force_columns[c].first) * contact.tangent +
                            tr.at(r, force_columns[c].second) * contact.normal;
      fmax = std::max(fmax, force.norm());
      f.separator(c == 0);
      f.raw("[");
      f.point(at);
      f.raw(",");
      f.point(force, 1);
      f.raw("]");
    }
    f.raw("]");
    t.separator(first);
    t.number(tr.at(r, 0), 9);
    if (first) t0 = tr.at(r, 0);
    t1 = tr.at(r, 0);
    // the whole centre of mass, and the centre of pressure on the surface (null: separated)
    m.separator(first);
    m.point(in_base(Vector2(tr.at(r, com_x), tr.at(r, com_y))));
    p.separator(first);
    p.number(has_cop ? tr.at(r, cop_x) : NAN, 4);
    // the base's pose in the plane of motion, and the plane's spin about the vertical axis
    b.separator(first);
    b.raw("[");
    b.number(o.x(), 3);
    b.raw(",");
    b.number(o.y(), 3);
    b.raw(",");
    b.number(std::atan2(R(1, 0), R(0, 0)), 5);
    b.raw(",");
    b.number(model.has_spin() ? q[model.spin_index()] : NAN, 5);
    b.raw("]");
  }
  const double width = std::max(1.0, xmax - xmin), height = std::max(1.0, ymax);
  std::string out;
  out.reserve(time.size() + segments.size() + forces.size() + coms.size() + cops.size() +
              bases.size() + 512);
  Text o(out);
  // (appended one by one: GCC 12 misreads a chain of string additions as overlapping copies)
  for (const auto& [name, text] : {std::pair<const char*, const std::string*>{"time", &time},
                                   {"segments", &segments},
                                   {"forces", &forces},
                                   {"com", &coms},
                                   {"cop", &cops},
                                   {"base", &bases}}) {
    o.raw(out.empty() ? "{\"" : "],\"");
    o.raw(name);
    o.raw("\":[");
    o.raw(*text);
  }
  o.raw("],\"bodies\":[");
  for (std::size_t k = 0; k < model.bodies().size(); ++k) {
    o.separator(k == 0);
    o.raw(nlohmann::json(model.bodies()[k].name).dump());
  }
  o.raw("],\"centre\":[");
  o.number(std::isfinite(xmin) ? 0.5 * (xmin + xmax) : 0.0, 6);
  o.raw(",0],\"scale\":");
  o.number(std::min(500.0 / (width + 1.0), 300.0 / (height + 0.3)), 6);
  o.raw(",\"force_scale\":");  // the largest force: half the height
  o.number(fmax > 0.0 ? 0.5 * height / fmax : 0.0, 12);
  o.raw(",\"frame_interval\":");
  o.number(frames > 1 ? (t1 - t0) / static_cast<double>(frames - 1) : 0.05, 9);
  o.raw(",\"spin_radius\":");
  o.number(model.spin_radius(), 6);
  o.raw("}");
  return out;
}

}  // namespace sepdyn
