#pragma once
/// \file
/// Random sweep axes (`sepdyn sweep --random PATH=DIST --samples N --seed S [--lhs]`): a field
/// drawn from a distribution for each of N samples. Sample s's value depends only on the seed,
/// the axis and s, so one run of the sweep can be reproduced alone from its row. With `lhs`
/// (Latin hypercube) each axis's N values fall one in each of its N equal-probability strata.

#include <cstdint>
#include <string>
#include <vector>

namespace sepdyn {

struct RandomAxis {
  std::string path;          ///< any --set path
  std::string distribution;  ///< uniform, normal, lognormal, list
  double a = 0.0, b = 0.0;   ///< uniform: [a, b); normal: mean, sd; lognormal: the log's mu, sigma
  std::vector<double> values;  ///< list: drawn with equal probability
};

/// Parses `PATH=uniform:A:B`, `PATH=normal:MEAN:SD`, `PATH=lognormal:MU:SIGMA` or
/// `PATH=list:V1,V2,...`; throws InputError naming `field` and what was expected.
RandomAxis parse_random_axis(const std::string& field, const std::string& text);

/// Latin hypercube strata of the `index`-th random axis: a permutation of 0..samples-1, from
/// `seed` (sample s falls in stratum strata[s]).
std::vector<std::size_t> latin_strata(std::size_t index, std::size_t samples, std::uint64_t seed);

/// The probability in (0, 1) of sample `sample` of the `index`-th random axis, from `seed`:
/// uniform, or uniform within its stratum of `strata` (latin_strata's) when given.
double random_unit(std::size_t index,
                   std::size_t sample,
                   std::uint64_t seed,
                   const std::vector<std::size_t>* strata = nullptr);

/// The axis's value at probability u: its distribution's quantile.
double random_value(const RandomAxis& axis, double u);

/// The seed a sweep gives the `field`-th noise or sea seed of run `run`'s scenario, from the
/// sweep's `seed`: SplitMix64 of the three, below 9e15 (a scenario's seeds are integers below it).
std::uint64_t run_seed(std::uint64_t seed, std::size_t run, std::size_t field);

/// The standard normal quantile: x with Phi(x) = p, 0 < p < 1.
double normal_quantile(double p);

}  // namespace sepdyn
