#include "sepdyn/analysis/random_axis.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <numeric>

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

// SplitMix64: a well-mixed 64-bit value of its input, so that each (seed, axis, sample) draws
// its own number with no generator state to replay
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// uniform in (0, 1): the top 53 bits, centred in their cell
double unit(std::uint64_t x) {
  return (static_cast<double>(x >> 11) + 0.5) * 0x1.0p-53;
}

double number(const std::string& field, const std::string& text, const std::string& what) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    throw InputError(field + ": '" + text + "': expected a number (" + what + ")");
  return v;
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> out(1);
  for (const char c : text) {
    if (c == by) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

std::uint64_t run_seed(std::uint64_t seed, std::size_t run, std::size_t field) {
  // a stream of its own, apart from the random axes' draws
  const std::uint64_t x = mix(mix(mix(seed ^ 0x5eedc0ffee5eedULL) + run) + field);
  return x % 9'000'000'000'000'000ULL;
}

double normal_quantile(double p) {
  // the lower half by bisection on Phi(x) = erfc(-x / sqrt 2) / 2, accurate into the far tail,
  // then two Newton steps; the upper half by symmetry
  if (p > 0.5) return -normal_quantile(1.0 - p);
  double lo = -40.0, hi = 0.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::numbers::sqrt2) < p ? lo : hi) = mid;
  }
  double x = 0.5 * (lo + hi);
  for (int i = 0; i < 2; ++i) {
    const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
    if (pdf > 0.0) x -= (0.5 * std::erfc(-x / std::numbers::sqrt2) - p) / pdf;
  }
  return x;
}

RandomAxis parse_random_axis(const std::string& field, const std::string& text) {
  const std::string expected =
      "expected PATH=uniform:A:B, PATH=normal:MEAN:SD, PATH=lognormal:MU:SIGMA or "
      "PATH=list:V1,V2,...";
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(field + " = " + text + ": " + expected);
  RandomAxis axis;
  axis.path = text.substr(0, eq);
  const std::vector<std::string> parts = split(text.substr(eq + 1), ':');
  axis.distribution = parts[0];
  const std::string at = field + " " + axis.path;
  if (axis.distribution == "list") {
    if (parts.size() != 2 || parts[1].empty())
      throw InputError(at + ": list: expected list:V1,V2,...");
    for (const std::string& v : split(parts[1], ','))
      axis.values.push_back(number(at, v, "a value"));
    return axis;
  }
  if (axis.distribution != "uniform" && axis.distribution != "normal" &&
      axis.distribution != "lognormal")
    throw InputError(at + ": '" + axis.distribution + "': " + expected);
  if (parts.size() != 3) throw InputError(at + ": " + axis.distribution + ": " + expected);
  axis.a = number(at, parts[1], "the first parameter");
  axis.b = number(at, parts[2], "the second parameter");
  if (axis.distribution == "uniform" && !(axis.b > axis.a))
    throw InputError(at + ": uniform:" + parts[1] + ":" + parts[2] + ": expected A < B");
  if (axis.distribution != "uniform" && !(axis.b > 0.0))
    throw InputError(at + ": " + axis.distribution + ": the spread " + parts[2] + " must be > 0");
  return axis;
}

namespace {
std::uint64_t stream_of(std::uint64_t seed, std::size_t index) {
  return mix(seed ^ mix(0x5eedULL + index));
}
}  // namespace

std::vector<std::size_t> latin_strata(std::size_t index, std::size_t samples, std::uint64_t seed) {
  // a random permutation by sorting random keys
  const std::uint64_t stream = stream_of(seed, index);
  std::vector<std::uint64_t> keys(samples);
  for (std::size_t k = 0; k < samples; ++k) keys[k] = mix(stream ^ mix(~k));
  std::vector<std::size_t> order(samples);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return keys[x] < keys[y]; });
  std::vector<std::size_t> strata(samples);
  for (std::size_t k = 0; k < samples; ++k) strata[order[k]] = k;
  return strata;
}

double random_unit(std::size_t index,
                   std::size_t sample,
                   std::uint64_t seed,
                   const std::vector<std::size_t>* strata) {
  const double u = unit(mix(stream_of(seed, index) ^ mix(sample)));
  if (strata == nullptr || strata->size() < 2) return u;
  return (static_cast<double>((*strata)[sample]) + u) / static_cast<double>(strata->size());
}

double random_value(const RandomAxis& axis, double u) {
  if (axis.distribution == "uniform") return axis.a + (axis.b - axis.a) * u;
  if (axis.distribution == "normal") return axis.a + axis.b * normal_quantile(u);
  if (axis.distribution == "lognormal") return std::exp(axis.a + axis.b * normal_quantile(u));
  const auto k = std::min(axis.values.size() - 1,
                          static_cast<std::size_t>(u * static_cast<double>(axis.values.size())));
  return axis.values[k];
}

}  // namespace sepdyn
