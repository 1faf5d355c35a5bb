// Motion profiles: exact derivatives (against finite differences of the value), rate-level
// profiles integrate to the value, the table spline interpolates with continuous curvature.

#include "sepdyn/model/motion_profile.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

constexpr double kH = 1e-4;
constexpr double kTol = 1e-7;

void expect_consistent(const MotionProfile& p, double t) {
  // rate = d value / dt, acceleration = d rate / dt
  const ProfileSample s = p.sample(t);
  const double rate_fd = (p.sample(t + kH).value - p.sample(t - kH).value) / (2 * kH);
  const double acc_fd = (p.sample(t + kH).rate - p.sample(t - kH).rate) / (2 * kH);
  EXPECT_NEAR(s.rate, rate_fd, kTol * std::max(1.0, std::abs(s.rate))) << "t = " << t;
  EXPECT_NEAR(s.acceleration, acc_fd, kTol * std::max(1.0, std::abs(s.acceleration)))
      << "t = " << t;
}

MotionProfile table_profile() {
  return MotionProfile::table({0.0, 0.5, 1.2, 2.0, 3.1}, {0.0, 0.4, -0.3, 0.8, 1.0});
}

TEST(MotionProfile, DerivativesAreConsistent) {
  const MotionProfile profiles[] = {
      MotionProfile::constant(0.7),
      MotionProfile::constant_rate(0.2, -1.5),
      MotionProfile::sine(0.3, 2.5, 0.4, 0.1),
      MotionProfile::smooth_ramp(0.5, 2.0, 1.0, 3.0),
      table_profile(),
      MotionProfile::sine(1.0, std::numbers::pi).of_rate(0.2),
      MotionProfile::smooth_ramp(0.0, 3.0, 0.5, 2.0).of_rate(-1.0),
      table_profile().of_rate(0.5),
      MotionProfile::sine(0.2, 1.0).add(MotionProfile::sine(0.1, 3.0, 1.0)),
  };
  for (const auto& p : profiles) {
    for (double t : {0.05, 0.3, 0.77, 1.3, 2.2, 2.9, 3.6, 5.0}) expect_consistent(p, t);
  }
}

TEST(MotionProfile, BreakpointsAreARampsEighthsAndATablesEnds) {
  MotionProfile p = MotionProfile::smooth_ramp(0.0, 1.0, 0.5, 2.0);
  p.add(MotionProfile::table({1.0, 1.5, 4.0}, {0.0, 1.0, 0.5}));
  p.add(MotionProfile::sine(1.0, 3.0));  // moves throughout: none of its own
  const std::vector<double> b = p.breakpoints();
  const std::vector<double> expected = {0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 4.0};
  ASSERT_EQ(b.size(), expected.size());
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_DOUBLE_EQ(b[i], expected[i]) << i;
  // the ramp's start is where it starts moving: just before it, it holds its value
  const ProfileSample before = p.sample(0.5 - 1e-9), at = p.sample(0.5);
  EXPECT_NEAR(before.value, at.value, 1e-8);
  EXPECT_TRUE(MotionProfile::constant_rate(0.0, 1.0).breakpoints().empty());
}

TEST(MotionProfile, RateLevelValueIsTheIntegral) {
  // betad = sin(pi t), beta(0) = 0: beta = (1 - cos(pi t)) / pi
  const MotionProfile p = MotionProfile::sine(1.0, std::numbers::pi).of_rate(0.0);
  for (double t : {0.0, 0.3, 1.0, 2.5}) {
    EXPECT_NEAR(p.sample(t).value, (1.0 - std::cos(std::numbers::pi * t)) / std::numbers::pi,
                1e-15);
    EXPECT_NEAR(p.sample(t).rate, std::sin(std::numbers::pi * t), 1e-15);
  }
  // a ramp of the rate from 0 to 3 over [1, 3]: beta(4) = 3 * (1 + 1) by symmetry of smoothstep
  const MotionProfile ramp = MotionProfile::smooth_ramp(0.0, 3.0, 1.0, 2.0).of_rate(0.0);
  EXPECT_NEAR(ramp.sample(4.0).value, 3.0 * 1.0 + 3.0 * 1.0, 1e-12);
  EXPECT_NEAR(ramp.sample(2.0).rate, 1.5, 1e-15);
}

TEST(MotionProfile, TableIntegralMatchesQuadrature) {
  const MotionProfile p = table_profile().of_rate(0.0);
  // Simpson's rule on the spline value, piecewise over each segment (exact for cubics)
  const MotionProfile v = table_profile();
  const double knots[] = {0.0, 0.5, 1.2, 2.0, 2.6};
  double integral = 0.0;
  for (int i = 0; i + 1 < 5; ++i) {
    const double a = knots[i], b = knots[i + 1];
    integral +=
        (b - a) / 6 * (v.sample(a).value + 4 * v.sample((a + b) / 2).value + v.sample(b).value);
  }
  EXPECT_NEAR(p.sample(2.6).value, integral, 1e-13);
}

TEST(MotionProfile, TableSplineInterpolatesWithNaturalEnds) {
  const MotionProfile p = table_profile();
  const double t[] = {0.0, 0.5, 1.2, 2.0, 3.1};
  const double y[] = {0.0, 0.4, -0.3, 0.8, 1.0};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(p.sample(t[i]).value, y[i], 1e-15);
  // curvature continuous across interior knots, zero at the ends
  for (int i = 1; i < 4; ++i) {
    EXPECT_NEAR(p.sample(t[i] - 1e-9).acceleration, p.sample(t[i] + 1e-9).acceleration, 1e-6);
  }
  EXPECT_NEAR(p.sample(1e-12).acceleration, 0.0, 1e-9);
  EXPECT_NEAR(p.sample(3.1 - 1e-12).acceleration, 0.0, 1e-9);
  // holds the end values outside the table
  EXPECT_EQ(p.sample(10.0).value, 1.0);
  EXPECT_EQ(p.sample(10.0).rate, 0.0);
}

// one file, several coordinates: a deck's heave and roll beside the time, each a profile of its
// own through its header's name; at the table's times each is its column exactly
TEST(MotionProfile, TableFromCsvTakesTheColumnItsHeaderNames) {
  const std::string path = ::testing::TempDir() + "/deck.csv";
  {
    std::ofstream out(path);
    out << "time,heave,roll\n0,0,0.01\n0.5,0.2,-0.02\n1,0.1,0.03\n1.5,-0.3,0\n";
  }
  const MotionProfile heave =
      MotionProfile::table_from_csv(path, MotionProfile::kMaxTableBytes, "heave");
  const MotionProfile roll =
      MotionProfile::table_from_csv(path, MotionProfile::kMaxTableBytes, "roll");
  const MotionProfile second = MotionProfile::table_from_csv(path);  // the second column
  const double t[] = {0, 0.5, 1, 1.5}, h[] = {0, 0.2, 0.1, -0.3}, r[] = {0.01, -0.02, 0.03, 0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(heave.sample(t[i]).value, h[i], 1e-15);
    EXPECT_NEAR(roll.sample(t[i]).value, r[i], 1e-15);
    EXPECT_EQ(second.sample(t[i]).value, heave.sample(t[i]).value);
  }
  EXPECT_THAT([&] { MotionProfile::table_from_csv(path, MotionProfile::kMaxTableBytes, "pitch"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "no value column 'pitch' (the header names time, heave, roll)")));
  {
    std::ofstream out(path);
    out << "0,0,0.01\n1,0.1,0.03\n";
  }
  EXPECT_THAT([&] { MotionProfile::table_from_csv(path, MotionProfile::kMaxTableBytes, "roll"); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("the file has no header line naming its columns")));
  std::remove(path.c_str());
}

// at its first and last times a table is its spline (the slope a run starting there starts on),
// and only beyond them does it hold its end values at rest
TEST(MotionProfile, ATableIsItsSplineAtItsOwnEnds) {
  const MotionProfile p = MotionProfile::table({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  const double h = 1e-6;
  for (const double t : {0.0, 2.0}) {
    const double inside = t == 0.0 ? t + h : t - h;
    EXPECT_NEAR(p.sample(t).rate, p.sample(inside).rate, 1e-5) << t;
    EXPECT_GT(std::abs(p.sample(t).rate), 1.0) << t;  // the spline's slope there: 1.5
  }
  EXPECT_EQ(p.sample(-0.5).rate, 0.0);
  EXPECT_EQ(p.sample(2.5).rate, 0.0);
  EXPECT_EQ(p.sample(2.5).value, 0.0);
}

TEST(MotionProfile, TableFromCsv) {
  const std::string path = ::testing::TempDir() + "/profile.csv";
  {
    std::ofstream out(path);
    out << "time,beta\n0,0\n1,1\n2,0\n";
  }
  const MotionProfile p = MotionProfile::table_from_csv(path);
  EXPECT_NEAR(p.sample(1.0).value, 1.0, 1e-15);
  {
    std::ofstream out(path);
    out << "time,beta\n0,0\n1,x\n";
  }
  // the line is named, not echoed (a table file pointed at a secret must not show it)
  try {
    MotionProfile::table_from_csv(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("line 3: expected 2 numbers or more (time, then the values)"));
    EXPECT_THAT(e.what(), ::testing::Not(::testing::HasSubstr("1 x")));
  }
  // larger than the limit, or not a regular file: refused before reading
  EXPECT_THAT([&] { MotionProfile::table_from_csv(path, 4); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("bytes, more than the limit of 4")));
  EXPECT_THAT([&] { MotionProfile::table_from_csv("/dev/zero"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("is not a regular file")));
  EXPECT_THAT([&] { MotionProfile::table_from_csv(::testing::TempDir()); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("is not a regular file")));
  std::remove(path.c_str());
}

TEST(MotionProfile, BadTablesAreRejected) {
  EXPECT_THAT(
      [] {
        MotionProfile::table({0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}, "spin.table");
      },
      ::testing::ThrowsMessage<InputError>(
          ::testing::HasSubstr("spin.table.time[2] = 1: times must be strictly increasing")));
  EXPECT_THAT([] { MotionProfile::table({0.0}, {0.0}, "t"); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("t.rows = 1: a table needs at least 2 rows")));
  EXPECT_THAT([] { MotionProfile::smooth_ramp(0, 1, 0, 0); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("smooth_ramp.duration = 0: must be > 0")));
}

}  // namespace
}  // namespace sepdyn
