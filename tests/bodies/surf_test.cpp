// A board floating on the sea (model/floating_board.hpp, examples/surf/): its heave and pitch
// under one regular wave follow their linear transfer functions, written out here from the
// waterplane's hydrostatics; the water carries the board and its rider, at rest and on average
// in a sea; the recorded sea is the spectrum's; and one seed gives one run, bit for bit.

#include <cmath>
#include <complex>
#include <cstring>
#include <numbers>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/model/sea_spectrum.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kRho = 1025.0, kG = 9.81, kLength = 2.1, kBeam = 0.55, kMass = 6.0;
constexpr double kInertia = 2.2;

std::string board_alone(const std::string& floats_extra, double end_time) {
  return "name: board\n"
         "subsystems:\n"
         "  - name: board\n"
         "    bodies: [{name: board, mass: 6, inertia: 2.2}]\n"
         "    joints:\n"
         "      - type: floating\n"
         "        child: board\n"
         "        coordinates: [xs, ys, ths]\n"
         "        floats: {length: 2.1, beam: 0.55, " +
         floats_extra +
         "}\n"
         "simulation: {end_time: " +
         std::to_string(end_time) +
         ", output_interval: 0.01, integrator: cvode-bdf, rtol: 1e-10, atol: 1e-12}\n";
}

// the complex amplitude Y of x(t) = c + Re(Y e^{i w t}) fitted over the rows from `from` on
std::complex<double> complex_amplitude(const Trajectory& tr,
                                       const std::string& column,
                                       double w,
                                       double from) {
  const std::vector<double> t = tr.series("time"), x = tr.series(column);
  std::vector<int> rows;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from) rows.push_back(static_cast<int>(i));
  Eigen::MatrixXd a(rows.size(), 3);
  Eigen::VectorXd b(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double tt = t[rows[r]];
    a.row(r) << 1.0, std::cos(w * tt), std::sin(w * tt);
    b[r] = x[rows[r]];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  return {c[1], -c[2]};  // a cos + b sin = Re((a - i b) e^{i w t})
}

TEST(Surf, UnderOneWaveTheBoardHeavesAndPitchesAsItsTransferFunctions) {
  // a wave small enough that the board never leaves the water (the linear range: the relative
  // heave stays below the draft at rest, m g / k_z = 5 mm)
  const double A = 0.002, w = 2.5, cz = 900.0, ct = 150.0;
  const ScenarioFile f =
      parse_scenario(board_alone("wave: {amplitude: 0.002, frequency: 2.5}, heave_damping: 900, "
                                 "pitch_damping: 150",
                                 40.0),
                     "board.yaml");
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  // a thin rectangular waterplane, and a flat plate's added mass at the surface
  const double kz = kRho * kG * kLength * kBeam;
  const double kt = kRho * kG * kBeam * std::pow(kLength, 3) / 12.0;
  const double az = kRho * std::numbers::pi * kBeam * kBeam * kLength / 8.0;
  const double at = az * kLength * kLength / 12.0;
  const std::complex<double> i(0.0, 1.0);
  // the wave A cos(w t - k x) over the board, -L/2 < x < L/2 (k = w^2 / g, deep water): the
  // buoyancy rho g B int eta dx is k_z A cos(w t) sin(u) / u, u = k L / 2, and its moment
  // rho g B int x eta dx = rho g B A sin(w t) (2 / k^2) (sin u - u cos u), which is k_t times
  // the point's slope A k sin(w t) times 3 (sin u - u cos u) / u^3
  const double k = w * w / kG, u = 0.5 * k * kLength;
  const double lift = std::sin(u) / u;
  const double moment = 2.0 * (std::sin(u) - u * std::cos(u)) / (k * k) * kRho * kG * kBeam;
  // (M + a) y'' + c y' + k y = (k + i w c) eta_plate
  const std::complex<double> heave =
      A * lift * (kz + i * w * cz) / (kz - (kMass + az) * w * w + i * w * cz);
  const std::complex<double> slope = -i * A * k;  // at the point: A k sin(w t)
  const std::complex<double> pitch =
      -i * A * moment / kt * (kt + i * w * ct) / (kt - (kInertia + at) * w * w + i * w * ct);
  // the transient has died (e^{-zeta w_n 25 s} < 1e-9) by 25 s
  const double period = 2.0 * std::numbers::pi / w;
  const double from = 40.0 - 5.0 * period;
  const std::complex<double> y = complex_amplitude(r.trajectory, "ys", w, from);
  const std::complex<double> th = complex_amplitude(r.trajectory, "ths", w, from);
  EXPECT_LT(std::abs(y - heave), 1e-6 * std::abs(heave)) << y << " vs " << heave;
  EXPECT_LT(std::abs(th - pitch), 1e-6 * std::abs(pitch)) << th << " vs " << pitch;
  // the recorded surface is the wave, and its slope
  EXPECT_LT(std::abs(complex_amplitude(r.trajectory, "wave.elevation", w, from) - A), 1e-11);
  EXPECT_LT(std::abs(complex_amplitude(r.trajectory, "wave.slope", w, from) - slope), 1e-11);
  // and the water always held it: the linear range
  for (double water : r.trajectory.series("ys.drive")) ASSERT_GT(water, 0.0);
  // nothing pushes the board along
  EXPECT_EQ(r.trajectory.series("xs").back(), 0.0);
}

TEST(Surf, TheWaterPushesTheBoardButNeverPullsItDown) {
  // a 0.2 m wave lifts the lone 6 kg board (5 mm of draft) clear of the surface in each period:
  // the linear buoyancy would pull it back; the water only lets it go
  const SimulationResult r =
      run(parse_scenario(board_alone("wave: {amplitude: 0.2, frequency: 2.5}", 10.0), "board.yaml")
              .scenario);
  ASSERT_TRUE(r.completed) << r.error;
  int released = 0;
  for (double water : r.trajectory.series("ys.drive")) {
    ASSERT_GE(water, 0.0);
    released += water == 0.0;
  }
  EXPECT_GT(released, 0);
}

TEST(Surf, TheWaterCarriesTheBoardAndItsRider) {
  // still water: the rider stands on the board, which floats at its static waterline
  const std::string file = std::string(SEPDYN_SOURCE_DIR) + "/examples/surf/standing.yaml";
  const ScenarioFile still =
      load_scenario(file, {"subsystems[0].joints[0].floats.sea.hs=1e-9", "simulation.end_time=2"});
  const SimulationResult s = run(still.scenario);
  ASSERT_TRUE(s.completed) << s.error;
  const double weight = (6.0 + 75.0) * kG;
  EXPECT_NEAR(s.trajectory.series("ys.drive").back(), weight, 1e-6 * weight);
  EXPECT_NEAR(s.trajectory.series("ys").back(), 0.0, 1e-6);
  EXPECT_NEAR(s.trajectory.series("front_foot.normal").back() +
                  s.trajectory.series("back_foot.normal").back(),
              75.0 * kG, 1e-6 * weight);

  // in the sea: the water's force on the board, averaged, is the weight (the heave's momentum
  // stays bounded), and both feet stay down
  const SimulationResult r = run(load_scenario(file).scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const std::vector<double> lift = r.trajectory.series("ys.drive");
  double mean = 0.0;
  for (double v : lift) mean += v / static_cast<double>(lift.size());
  EXPECT_NEAR(mean, weight, 5e-3 * weight);
  for (const char* foot : {"front_foot.mode", "back_foot.mode"}) {
    for (double m : r.trajectory.series(foot)) ASSERT_NE(m, 2.0) << foot;
  }
  // the board follows the sea: its heave is the surface's, less a little
  double worst = 0.0, amplitude = 0.0;
  const std::vector<double> ys = r.trajectory.series("ys"),
                            eta = r.trajectory.series("wave.elevation");
  for (std::size_t k = 0; k < ys.size(); ++k) {
    worst = std::max(worst, std::abs(ys[k] - eta[k]));
    amplitude = std::max(amplitude, std::abs(eta[k]));
  }
  EXPECT_LT(worst, 0.2 * amplitude);
}

// The rider's Newton-Euler balance from the recorded columns alone: the feet's forces (shear
// along the deck, normal across it) and gravity against m a and I alpha, by central differences
// of the recorded motion; the largest residual over the run, in units of the weight (and of the
// weight times 1 m), skipping the rows next to a change of a foot's mode.
double rider_balance_residual(const Trajectory& tr) {
  const double m = 75.0, inertia = 10.0, height = 0.8, half_stance = 0.3;
  const std::vector<double> t = tr.series("time"), xr = tr.series("xr"), yr = tr.series("yr"),
                            thr = tr.series("thr"), ths = tr.series("ths");
  const std::vector<double> shear[2] = {tr.series("front_foot.shear"),
                                        tr.series("back_foot.shear")};
  const std::vector<double> normal[2] = {tr.series("front_foot.normal"),
                                         tr.series("back_foot.normal")};
  const std::vector<double> mode[2] = {tr.series("front_foot.mode"), tr.series("back_foot.mode")};
  const auto com = [&](std::size_t k) {
    return Eigen::Vector2d(xr[k] - height * std::sin(thr[k]), yr[k] + height * std::cos(thr[k]));
  };
  double worst = 0.0;
  for (std::size_t k = 2; k + 2 < t.size(); ++k) {
    bool steady = true;
    for (int f = 0; f < 2; ++f)
      for (std::size_t j = k - 2; j <= k + 2; ++j) steady &= mode[f][j] == mode[f][k];
    if (!steady) continue;
    const double h = t[k + 1] - t[k];
    const Eigen::Vector2d a = (com(k + 1) - 2.0 * com(k) + com(k - 1)) / (h * h);
    const double alpha = (thr[k + 1] - 2.0 * thr[k] + thr[k - 1]) / (h * h);
    const Eigen::Vector2d tangent(std::cos(ths[k]), std::sin(ths[k])), n(-tangent.y(), tangent.x());
    Eigen::Vector2d force(0.0, -m * kG);
    double moment = 0.0;
    for (int f = 0; f < 2; ++f) {
      const Eigen::Vector2d load = shear[f][k] * tangent + normal[f][k] * n;
      const double along = f == 0 ? half_stance : -half_stance;
      const Eigen::Vector2d foot(xr[k] + along * std::cos(thr[k]),
                                 yr[k] + along * std::sin(thr[k]));
      const Eigen::Vector2d r = foot - com(k);
      force += load;
      moment += r.x() * load.y() - r.y() * load.x();
    }
    worst = std::max(
        {worst, (force - m * a).norm() / (m * kG), std::abs(moment - inertia * alpha) / (m * kG)});
  }
  return worst;
}

TEST(Surf, InTheSteepSeaTheBackFootLeavesAndTheRiderObeysNewtonThroughout) {
  const std::string file = std::string(SEPDYN_SOURCE_DIR) + "/examples/surf/steep-sea.yaml";
  const ScenarioFile f = load_scenario(file, {"simulation.output_interval=0.001"});
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_FALSE(r.events.empty());
  const ContactEvent& first = r.events.front();
  EXPECT_EQ(first.contact, "back_foot");
  EXPECT_EQ(first.kind, EventKind::LiftOff);
  // it leaves where its support has fallen to nothing, from a stance that held both feet
  EXPECT_LT(std::abs(first.force[1]), 1e-6 * 75.0 * kG);
  const std::vector<double> t = r.trajectory.series("time"),
                            back = r.trajectory.series("back_foot.normal");
  for (std::size_t k = 0; k < t.size() && t[k] < first.time - 0.05; ++k) EXPECT_GT(back[k], 0.0);
  EXPECT_LT(rider_balance_residual(r.trajectory), 1e-3);
  // and the standing surfer, both feet down for the whole record
  const SimulationResult s =
      run(load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/surf/standing.yaml",
                        {"simulation.output_interval=0.001", "simulation.end_time=10"})
              .scenario);
  ASSERT_TRUE(s.completed) << s.error;
  EXPECT_LT(rider_balance_residual(s.trajectory), 1e-3);
}

TEST(Surf, OneSeedOneRunAndTheRecordedSeaHasItsSpectrumsHeight) {
  const std::string file = std::string(SEPDYN_SOURCE_DIR) + "/examples/surf/standing.yaml";
  const std::vector<std::string> sets = {"simulation.end_time=5"};
  const SimulationResult a = run(load_scenario(file, sets).scenario);
  const SimulationResult b = run(load_scenario(file, sets).scenario);
  ASSERT_TRUE(a.completed && b.completed);
  ASSERT_EQ(a.trajectory.num_rows(), b.trajectory.num_rows());
  for (const std::string& c : a.trajectory.names()) {
    const std::vector<double> x = a.trajectory.series(c), y = b.trajectory.series(c);
    // bit for bit, NaN (a centre of pressure with no base contact) as NaN
    EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0) << c;
  }

  // a whole repeat of the synthesised sea (2 pi / dw, 363 s), the board alone: 4 sigma = Hs
  const double wp = 2.0 * std::numbers::pi / 8.0, dw = 4.5 * wp / 200.0;
  const SimulationResult sea =
      run(parse_scenario(board_alone("sea: {hs: 1, tp: 8, seed: 3}", 2.0 * std::numbers::pi / dw),
                         "sea.yaml")
              .scenario);
  ASSERT_TRUE(sea.completed) << sea.error;
  std::vector<double> eta = sea.trajectory.series("wave.elevation");
  eta.pop_back();  // the last sample is the first again
  double sum = 0.0, squares = 0.0;
  for (double v : eta) {
    sum += v;
    squares += v * v;
  }
  const double n = static_cast<double>(eta.size());
  EXPECT_NEAR(4.0 * std::sqrt(squares / n - sum * sum / (n * n)), 1.0, 0.03);
}

TEST(Surf, TheSeasSlopeIsTheSpaceDerivativeOfItsElevation) {
  // one component: eta = a cos(w t + phi) travelling in +x has d eta / dx = -(w / g) d eta / dt
  SeaState one;
  one.components = 1;
  const double w =
      (one.low + 0.5 * (one.high - one.low)) * 2.0 * std::numbers::pi / one.peak_period;
  const MotionProfile eta = sea_elevation(one), slope = sea_slope(one, kG);
  for (double t = 0.0; t < 20.0; t += 0.7)
    EXPECT_NEAR(slope.sample(t).value, -(w / kG) * eta.sample(t).rate, 1e-12);
  // many: the slope's variance is the fourth spectral moment over g^2
  SeaState sea;
  const double wp = 2.0 * std::numbers::pi / sea.peak_period;
  double m4 = 0.0;
  const int bins = 200000;
  for (int k = 0; k < bins; ++k) {
    const double dw = (sea.high - sea.low) * wp / bins, x = sea.low * wp + (k + 0.5) * dw;
    m4 += std::pow(x, 4) * jonswap_density(sea, x) * dw;
  }
  const MotionProfile s = sea_slope(sea, kG);
  const double record = 2.0 * std::numbers::pi / ((sea.high - sea.low) * wp / sea.components);
  double squares = 0.0;
  const int n = 40000;
  for (int k = 0; k < n; ++k) squares += std::pow(s.sample(record * k / n).value, 2) / n;
  EXPECT_NEAR(squares, m4 / (kG * kG), 0.03 * m4 / (kG * kG));
}

TEST(Surf, BadFloatsNameTheField) {
  const auto fails = [](const std::string& extra, const std::string& message) {
    EXPECT_THAT([&] { parse_scenario(board_alone(extra, 1.0), "b.yaml"); },
                ThrowsMessage<InputError>(HasSubstr(message)))
        << extra;
  };
  fails("sea: {hs: 1, tp: 8}, density: -1", "b.yaml:9: subsystems[0].joints[0].floats.density");
  fails("sea: {hs: 0, tp: 8}", "floats.sea.hs");
  fails("wave: {amplitude: 1, frequency: 1}, sea: {hs: 1, tp: 8}", "give the sea");
  fails("density: 1000", "floats.sea = missing");
  fails("sea: {hs: 1, tp: 8}, damping_ratio: -0.1", "floats.damping_ratio");
  // a float heaves and pitches: its joint names both
  EXPECT_THAT(
      [] {
        parse_scenario(
            "model:\n  bodies: [{name: b, mass: 1}]\n  joints:\n"
            "    - {type: floating, child: b, coordinates: {x: xb, y: yb},\n"
            "       floats: {sea: {hs: 1, tp: 8}}}\n",
            "c.yaml");
      },
      ThrowsMessage<InputError>(HasSubstr("c.yaml:5: model.joints[0].floats = given: a float "
                                          "heaves and pitches")));
}

}  // namespace
}  // namespace sepdyn
