#include "sepdyn/model/motion_profile.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

// derivatives of a primitive: order -1 is the integral from 0 to t, 0 the value, 1 and 2 the
// first and second derivatives
struct Derivs {
  double integral, value, d1, d2;
};

Derivs eval(const MotionProfile::Polynomial& p, double t) {
  // Horner for the value, its two derivatives and its integral from 0
  Derivs d{0.0, 0.0, 0.0, 0.0};
  for (std::size_t k = p.c.size(); k-- > 0;) {
    const double ck = p.c[k], kk = static_cast<double>(k);
    d.integral = d.integral * t + ck / (kk + 1.0);
    d.value = d.value * t + ck;
    if (k >= 1) d.d1 = d.d1 * t + kk * ck;
    if (k >= 2) d.d2 = d.d2 * t + kk * (kk - 1.0) * ck;
  }
  d.integral *= t;
  return d;
}

Derivs eval(const MotionProfile::Sine& p, double t) {
  const double w = p.angular_frequency, arg = w * t + p.phase;
  const double s = std::sin(arg), c = std::cos(arg);
  // integral_0^t A sin(w s + phi) ds = A/w (cos phi - cos(w t + phi)); A t sin(phi) when w = 0
  const double integral =
      w == 0.0 ? p.amplitude * t * p.sin_phase : p.amplitude / w * (p.cos_phase - c);
  return {integral, p.amplitude * s, p.amplitude * w * c, -p.amplitude * w * w * s};
}

Derivs eval(const MotionProfile::SmoothRamp& p, double t) {
  const double jump = p.to - p.from, T = p.duration;
  if (t <= p.start) return {p.from * t, p.from, 0.0, 0.0};
  if (t >= p.start + T) {
    // the ramp's own integral is jump * T * S(1) with S(1) = 1/2
    return {p.from * t + jump * (0.5 * T + (t - p.start - T)), p.to, 0.0, 0.0};
  }
  const double u = (t - p.start) / T, u2 = u * u, u3 = u2 * u;
  const double s = u3 * (10.0 - 15.0 * u + 6.0 * u2);        // 10u^3 - 15u^4 + 6u^5
  const double ds = 30.0 * u2 * (1.0 - 2.0 * u + u2);        // 30u^2 - 60u^3 + 30u^4
  const double dds = 60.0 * u * (1.0 - 3.0 * u + 2.0 * u2);  // 60u - 180u^2 + 120u^3
  const double S = u3 * u * (2.5 - 3.0 * u + u2);            // integral_0^u s
  return {p.from * t + jump * T * S, p.from + jump * s, jump * ds / T, jump * dds / (T * T)};
}

Derivs eval(const MotionProfile::Table& p, double t) {
  const auto& x = p.time;
  const auto& y = p.value;
  const auto& m = p.second_derivative;
  const std::size_t n = x.size();
  // integral from 0 (time[0] >= 0 is enforced): the table holds value[0] before time[0] and
  // value[n-1] after time[n-1]; at its ends it is the spline's own (a run that starts where its
  // table starts starts on the spline's slope, not on the held value's zero one)
  const double head = y[0] * x[0];
  if (t < x[0]) return {y[0] * t, y[0], 0.0, 0.0};
  if (t > x[n - 1])
    return {head + p.integral[n - 1] + y[n - 1] * (t - x[n - 1]), y[n - 1], 0.0, 0.0};
  const std::size_t i = std::min(
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin()) - 1, n - 2);
  const double h = x[i + 1] - x[i];
  const double a = (x[i + 1] - t) / h, b = (t - x[i]) / h;
  const double value =
      a * y[i] + b * y[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6.0;
  const double d1 = (y[i + 1] - y[i]) / h - (3.0 * a * a - 1.0) / 6.0 * h * m[i] +
                    (3.0 * b * b - 1.0) / 6.0 * h * m[i + 1];
  const double d2 = a * m[i] + b * m[i + 1];
  // integral over [x_i, t] of the cubic in closed form (d(t)/dt = h db = -h da)
  const double b2 = b * b, a2 = a * a;
  const double seg = h * (y[i] * (1.0 - a2) / 2.0 + y[i + 1] * b2 / 2.0) +
                     h * h * h / 6.0 *
                         (m[i] * ((1.0 - a2 * a2) / 4.0 - (1.0 - a2) / 2.0) +
                          m[i + 1] * (b2 * b2 / 4.0 - b2 / 2.0));
  return {head + p.integral[i] + seg, value, d1, d2};
}

}  // namespace

MotionProfile MotionProfile::constant(double value) {
  return polynomial({value});
}

MotionProfile MotionProfile::constant_rate(double initial, double rate) {
  return polynomial({initial, rate});
}

MotionProfile MotionProfile::polynomial(std::vector<double> coefficients) {
  for (std::size_t k = 0; k < coefficients.size(); ++k) {
    check_input(std::isfinite(coefficients[k]),
                "polynomial.coefficients[" + std::to_string(k) + "]", coefficients[k],
                "must be finite");
  }
  MotionProfile p;
  p.terms_.push_back(Polynomial{std::move(coefficients)});
  return p;
}

MotionProfile MotionProfile::sine(double amplitude,
                                  double angular_frequency,
                                  double phase,
                                  double offset) {
  MotionProfile p;
  p.terms_.push_back(Sine{amplitude, angular_frequency, phase, std::cos(phase), std::sin(phase)});
  if (offset != 0.0) p.terms_.push_back(Polynomial{{offset}});
  return p;
}

MotionProfile MotionProfile::smooth_ramp(double from, double to, double start, double duration) {
  check_input(duration > 0.0, "smooth_ramp.duration", duration, "must be > 0");
  check_input(start >= 0.0, "smooth_ramp.start", start, "must be >= 0");
  MotionProfile p;
  p.terms_.push_back(SmoothRamp{from, to, start, duration});
  return p;
}

MotionProfile MotionProfile::table(std::vector<double> time,
                                   std::vector<double> value,
                                   const std::string& field) {
  check_input(time.size() >= 2, field + ".rows", time.size(), "a table needs at least 2 rows");
  check_input(time.size() == value.size(), field + ".rows", value.size(),
              "must equal the number of times (" + std::to_string(time.size()) + ")");
  for (std::size_t i = 0; i < time.size(); ++i) {
    check_input(std::isfinite(time[i]) && std::isfinite(value[i]),
                field + ".row[" + std::to_string(i) + "]", time[i], "must be finite");
    if (i > 0) {
      check_input(time[i] > time[i - 1], field + ".time[" + std::to_string(i) + "]", time[i],
                  "times must be strictly increasing");
    }
  }
  const std::size_t n = time.size();
  // natural spline moments (zero at both ends): tridiagonal system, Thomas algorithm
  std::vector<double> m(n, 0.0);
  if (n > 2) {
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = time[i] - time[i - 1], h1 = time[i + 1] - time[i];
      const double rhs = 6.0 * ((value[i + 1] - value[i]) / h1 - (value[i] - value[i - 1]) / h0);
      const double denom = 2.0 * (h0 + h1) - h0 * c[i - 1];
      c[i] = h1 / denom;
      d[i] = (rhs - h0 * d[i - 1]) / denom;
    }
    for (std::size_t i = n - 2; i >= 1; --i) m[i] = d[i] - c[i] * m[i + 1];
  }
  Table t;
  t.time = std::move(time);
  t.value = std::move(value);
  t.second_derivative = std::move(m);
  t.integral.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = t.time[i + 1] - t.time[i];
    // integral of one segment: h (y_i + y_i+1)/2 - h^3 (m_i + m_i+1)/24
    t.integral[i + 1] = t.integral[i] + h * (t.value[i] + t.value[i + 1]) / 2.0 -
                        h * h * h * (t.second_derivative[i] + t.second_derivative[i + 1]) / 24.0;
  }
  check_input(t.time[0] >= 0.0, field + ".time[0]", t.time[0], "must be >= 0");
  MotionProfile p;
  p.terms_.emplace_back(std::in_place_type<Table>, std::move(t));
  return p;
}

MotionProfile MotionProfile::table_from_csv(const std::string& path,
                                            std::uintmax_t max_bytes,
                                            const std::string& column) {
  // a device (/dev/zero) would be read forever and a huge file into memory: only regular files
  // up to max_bytes
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw InputError("table file '" + path + "': cannot be opened (no such file)");
  if (!std::filesystem::is_regular_file(status))
    throw InputError("table file '" + path + "': is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > max_bytes) {
    throw InputError("table file '" + path + "': " + std::to_string(size) +
                     " bytes, more than the limit of " + std::to_string(max_bytes));
  }
  std::ifstream in(path);
  if (!in) throw InputError("table file '" + path + "': cannot be opened");
  std::vector<double> time, value;
  std::vector<std::string> header;
  std::size_t index = 1;  // the value's column
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    std::vector<double> numbers;
    for (double v = 0.0; row >> v;) numbers.push_back(v);
    const bool numeric = row.eof() && numbers.size() >= 2;
    if (!numeric && time.empty() && header.empty()) {
      // the header: the columns' names
      std::istringstream names(line);
      for (std::string n; names >> n;) header.push_back(n);
      if (!column.empty()) {
        const auto at = std::find(header.begin(), header.end(), column);
        std::string all;
        for (const std::string& n : header) all += (all.empty() ? "" : ", ") + n;
        if (at == header.end() || at == header.begin())
          throw InputError("table file '" + path + "': no value column '" + column +
                           "' (the header names " + all + ")");
        index = static_cast<std::size_t>(at - header.begin());
      }
      continue;
    }
    if (!numeric || numbers.size() <= index) {
      // the line itself is not echoed: the file may be one that should not be shown
      throw InputError("table file '" + path + "', line " + std::to_string(line_no) +
                       ": expected " + std::to_string(index + 1) +
                       " numbers or more (time, then the values)");
    }
    time.push_back(numbers[0]);
    value.push_back(numbers[index]);
  }
  if (!column.empty() && header.empty())
    throw InputError("table file '" + path + "': column '" + column +
                     "' asked for, but the file has no header line naming its columns");
  return table(std::move(time), std::move(value), "table file '" + path + "'");
}

MotionProfile& MotionProfile::add(const MotionProfile& other) {
  check_input(other.is_rate_ == is_rate_, "profile.add", other.is_rate_,
              "both profiles must be given on the same level (coordinate or rate)");
  terms_.insert(terms_.end(), other.terms_.begin(), other.terms_.end());
  initial_ += other.initial_;
  return *this;
}

MotionProfile MotionProfile::of_rate(double initial) const {
  MotionProfile p = *this;
  p.is_rate_ = true;
  p.initial_ = initial;
  return p;
}

std::vector<double> MotionProfile::breakpoints() const {
  std::vector<double> out;
  for (const Term& term : terms_) {
    if (const auto* r = std::get_if<SmoothRamp>(&term)) {
      for (int k = 0; k <= kRampParts; ++k) out.push_back(r->start + r->duration * k / kRampParts);
    } else if (const auto* table = std::get_if<Table>(&term)) {
      out.insert(out.end(), {table->time.front(), table->time.back()});
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

ProfileSample MotionProfile::sample(double t) const {
  ProfileSample s;
  for (const Term& term : terms_) {
    const Derivs d = std::visit([t](const auto& prim) { return eval(prim, t); }, term);
    if (is_rate_) {
      s.value += d.integral;
      s.rate += d.value;
      s.acceleration += d.d1;
    } else {
      s.value += d.value;
      s.rate += d.d1;
      s.acceleration += d.d2;
    }
  }
  if (is_rate_) s.value += initial_;
  return s;
}

}  // namespace sepdyn
