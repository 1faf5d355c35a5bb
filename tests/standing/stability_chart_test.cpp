// The stability chart of the delayed inverted pendulum over (KP, KD) against its D-subdivision:
// at s = i w the characteristic function J s^2 - m g h + (KP + KD s) e^{-s tau} vanishes on
//   KP(w) = (J w^2 + m g h) cos(w tau),  KD(w) = (J w^2 + m g h) sin(w tau) / w
// and at s = 0 on KP = m g h. The stable region is bounded by the curve from w = 0, where it
// meets that line at KD = m g h tau, to the first w where KP(w) = m g h again.

#include "sepdyn/analysis/stability_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

constexpr double kJ = 66.0, kMgh = 75.0 * 9.81 * 0.83, kTau = 0.2;
const std::string kFile =
    std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/delayed-pendulum.yaml";

using Polygon = std::vector<std::array<double, 2>>;

Polygon stable_region() {
  Polygon p;
  for (double w = 1e-6;; w += 1e-3) {
    const double a = kJ * w * w + kMgh;
    const double kp = a * std::cos(w * kTau), kd = a * std::sin(w * kTau) / w;
    if (w > 1e-3 && kp < kMgh) break;
    p.push_back({kp, kd});
  }
  return p;  // closed by the segment on KP = m g h
}

bool inside(const Polygon& p, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i][1] > y) != (p[j][1] > y) &&
        x < (p[j][0] - p[i][0]) * (y - p[i][1]) / (p[j][1] - p[i][1]) + p[i][0])
      in = !in;
  }
  return in;
}

// distance to the polygon's edges in units of the grid's cells
double cells_from_edge(const Polygon& p, double x, double y, double hx, double hy) {
  double best = INFINITY;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    const double ax = p[j][0] / hx, ay = p[j][1] / hy, bx = p[i][0] / hx, by = p[i][1] / hy;
    const double px = x / hx, py = y / hy;
    const double t = std::clamp(((px - ax) * (bx - ax) + (py - ay) * (by - ay)) /
                                    ((bx - ax) * (bx - ax) + (by - ay) * (by - ay) + 1e-300),
                                0.0, 1.0);
    best = std::min(best, std::hypot(px - ax - t * (bx - ax), py - ay - t * (by - ay)));
  }
  return best;
}

TEST(StabilityChart, MatchesTheDSubdivisionOfTheDelayedPendulum) {
  const ParameterAxis kp = parse_parameter_axis("--chart", "controller.gains[0].kp=500:2500:31");
  const ParameterAxis kd = parse_parameter_axis("--chart", "controller.gains[0].kd=0:800:31");
  const StabilityChart chart = stability_chart(
      [&](double x, double y) {
        return load_scenario(kFile,
                             {kp.path + "=" + std::to_string(x), kd.path + "=" + std::to_string(y)})
            .scenario;
      },
      kp, kd, 0.0, 2);
  ASSERT_EQ(chart.cells.size(), 31u * 31u);
  EXPECT_EQ(chart.failed, 0);
  const Polygon region = stable_region();
  const double hx = 2000.0 / 30, hy = 800.0 / 30;
  int checked = 0, stable = 0;
  for (const ChartCell& c : chart.cells) {
    ASSERT_TRUE(c.ok) << c.failure;
    if (cells_from_edge(region, c.x, c.y, hx, hy) < 0.75) continue;  // at the boundary
    ++checked;
    const bool expected = inside(region, c.x, c.y);
    stable += expected ? 1 : 0;
    EXPECT_EQ(c.rightmost.real() < 0.0, expected) << c.x << " " << c.y;
  }
  EXPECT_GT(checked, 800);
  EXPECT_GT(stable, 20);  // the region is not empty on this grid
}

}  // namespace
}  // namespace sepdyn
