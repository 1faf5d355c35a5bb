// Random sweep axes (analysis/random_axis.hpp): the normal quantile against known values and its
// own inverse, Latin hypercube strata, the moments of each distribution, a sample's value fixed
// by the seed and its index alone, and a sweep over random and grid axes together.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/analysis/random_axis.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/study/sweep.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

double phi(double x) {
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

TEST(RandomAxis, TheNormalQuantileInvertsThePhiFunction) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.8413447460685429), 1.0, 1e-12);
  for (const double p : {1e-12, 1e-6, 0.01, 0.3, 0.7, 0.99, 1.0 - 1e-9})
    EXPECT_NEAR(phi(normal_quantile(p)), p, 1e-13 * std::max(1.0, 1.0 / p) * p + 1e-16) << p;
}

TEST(RandomAxis, LatinHypercubeDrawsOnePerStratumOnEveryAxis) {
  const std::size_t n = 97;
  const RandomAxis uniform = parse_random_axis("--random", "a=uniform:2:5");
  const RandomAxis normal = parse_random_axis("--random", "b=normal:10:3");
  for (std::size_t axis = 0; axis < 2; ++axis) {
    const std::vector<std::size_t> strata = latin_strata(axis, n, 42);
    std::set<std::size_t> hit;
    for (std::size_t s = 0; s < n; ++s) {
      const double u = random_unit(axis, s, 42, &strata);
      const double v = random_value(axis == 0 ? uniform : normal, u);
      // back to the probability through the distribution's CDF
      const double p = axis == 0 ? (v - 2.0) / 3.0 : phi((v - 10.0) / 3.0);
      hit.insert(static_cast<std::size_t>(p * static_cast<double>(n)));
    }
    EXPECT_EQ(hit.size(), n) << "axis " << axis << ": every stratum once";
  }
}

TEST(RandomAxis, EachDistributionHasItsMoments) {
  const std::size_t n = 4000;
  const RandomAxis normal = parse_random_axis("--random", "x=normal:3:0.5");
  const RandomAxis lognormal = parse_random_axis("--random", "x=lognormal:1:0.25");
  const RandomAxis list = parse_random_axis("--random", "x=list:1,2,4");
  std::vector<double> a, b;
  std::vector<int> counts(5, 0);
  for (std::size_t s = 0; s < n; ++s) {
    a.push_back(random_value(normal, random_unit(0, s, 7)));
    b.push_back(std::log(random_value(lognormal, random_unit(1, s, 7))));
    ++counts[static_cast<std::size_t>(random_value(list, random_unit(2, s, 7)))];
  }
  const auto mean = [](const std::vector<double>& v) {
    double m = 0.0;
    for (const double x : v) m += x;
    return m / static_cast<double>(v.size());
  };
  const auto sd = [&](const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0.0;
    for (const double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
  };
  // 4000 draws: the mean to a few standard errors, sd / sqrt(n) = 0.0079 for 0.5
  EXPECT_NEAR(mean(a), 3.0, 0.04);
  EXPECT_NEAR(sd(a), 0.5, 0.03);
  EXPECT_NEAR(mean(b), 1.0, 0.02) << "the log of a lognormal is normal";
  EXPECT_NEAR(sd(b), 0.25, 0.015);
  EXPECT_EQ(counts[0] + counts[3], 0) << "only the listed values";
  for (const int k : {1, 2, 4}) EXPECT_NEAR(counts[k], n / 3.0, 120.0) << k;
}

TEST(RandomAxis, ASamplesValueIsFixedByTheSeedAndItsIndex) {
  EXPECT_EQ(random_unit(0, 17, 5), random_unit(0, 17, 5));
  EXPECT_NE(random_unit(0, 17, 5), random_unit(0, 17, 6)) << "another seed";
  EXPECT_NE(random_unit(0, 17, 5), random_unit(1, 17, 5)) << "another axis";
  EXPECT_NE(random_unit(0, 17, 5), random_unit(0, 18, 5)) << "another sample";
}

TEST(RandomAxis, BadAxesAreNamed) {
  EXPECT_THAT([] { parse_random_axis("--random", "kp=gauss:1:2"); },
              ThrowsMessage<InputError>(HasSubstr("'gauss'")));
  EXPECT_THAT([] { parse_random_axis("--random", "kp=uniform:5:1"); },
              ThrowsMessage<InputError>(HasSubstr("A < B")));
  EXPECT_THAT([] { parse_random_axis("--random", "kp=normal:5:0"); },
              ThrowsMessage<InputError>(HasSubstr("must be > 0")));
  EXPECT_THAT([] { parse_random_axis("--random", "kp=list:1,x"); },
              ThrowsMessage<InputError>(HasSubstr("'x'")));
  EXPECT_THAT([] { parse_random_axis("--random", "uniform:1:2"); },
              ThrowsMessage<InputError>(HasSubstr("expected PATH=")));
}

TEST(RandomSweep, EveryGridPointGetsTheSameSamplesAndTheRowsTheirValues) {
  SweepSpec spec;
  spec.file = std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case1.yaml";
  spec.sets = {"simulation.end_time=0.5"};
  spec.grid = {parse_parameter_axis("--grid", "controller.kd=20:40:2")};
  spec.random = {parse_random_axis("--random", "controller.kp=uniform:300:500")};
  spec.samples = 3;
  spec.seed = 11;
  spec.latin_hypercube = true;
  spec.threads = 2;
  ASSERT_EQ(sweep_size(spec), 6u);
  const std::vector<SweepRow> rows = run_sweep(spec);
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_EQ(rows[s].values[0], 20.0);
    EXPECT_EQ(rows[3 + s].values[0], 40.0);
    EXPECT_EQ(rows[s].values[1], rows[3 + s].values[1]) << "the same draws at each grid point";
    EXPECT_THAT(rows[s].set, HasSubstr("--set controller.kp="));
    EXPECT_EQ(rows[s].status, "completed") << rows[s].message;
  }
}

}  // namespace
}  // namespace sepdyn
