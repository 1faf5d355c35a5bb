// Reading runs back and comparing them (sepdyn report): a CSV reads back to the very doubles
// written, and the overlay's table reports each run's loss of support where the physics puts
// it: the foot-tip stance on a platform tilting at two rates loses its heel at the same tilt,
// the static one (the centre of pressure reaching the toe, tests/standing/finite_foot_test.cpp),
// so at times in the inverse ratio of the rates.

#include "sepdyn/io/overlay_report.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/csv.hpp"
#include "sepdyn/io/run_outputs.hpp"

namespace sepdyn {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sepdyn_overlay_test_" + name);
  fs::remove_all(p);
  return p;
}

TEST(ReadCsv, ReadsBackTheVeryDoublesAndTheQuotedNames) {
  Trajectory tr;
  tr.add_column("time", "s");
  tr.add_column("a,b \"quoted\"", "m");
  const double values[] = {0.1,
                           1.0 / 3.0,
                           -0.0,
                           1e-300,
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  for (const double v : values) tr.add_row({v, -v});
  const fs::path path = scratch("roundtrip.csv");
  write_csv(tr, path.string());
  const Trajectory back = read_csv(path.string());
  ASSERT_EQ(back.names(), tr.names());
  ASSERT_EQ(back.num_rows(), tr.num_rows());
  for (std::size_t r = 0; r < tr.num_rows(); ++r) {
    for (std::size_t c = 0; c < 2; ++c) {
      const double a = tr.at(r, c), b = back.at(r, c);
      if (std::isnan(a)) {
        EXPECT_TRUE(std::isnan(b));
      } else {
        EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << a << " read back as " << b;
      }
    }
  }
}

TEST(ReadCsv, DropsALastLineCutShortAndNamesABadField) {
  const fs::path path = scratch("cut.csv");
  std::ofstream(path) << "time,x\n0,1\n0.5,2\n1,";
  const Trajectory cut = read_csv(path.string());
  EXPECT_EQ(cut.num_rows(), 2u) << "the killed run's half-written row is dropped";
  std::ofstream(path) << "time,x\n0,1\n0.5,two\n1,3\n";
  try {
    read_csv(path.string());
    FAIL() << "a field that is not a number is an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3, column 'x': 'two' is not a number"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(path) << "time,x\n0,1,2\n";
  EXPECT_THROW(read_csv(path.string()), InputError);
}

TEST(OverlayReport, EachRunLosesItsHeelAtTheStaticTipTilt) {
  const std::string file = std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/foot-tip.yaml";
  const fs::path root = scratch("runs");
  std::vector<std::string> folders;
  const double rates[] = {0.01, 0.02};
  for (const double rate : rates) {
    const ScenarioFile scenario =
        load_scenario(file, {"base.tilt.profile.rate=" + std::to_string(-rate),
                             "simulation.end_time=" + std::to_string(0.21 / rate)});
    const SimulationResult result = run(scenario.scenario);
    ASSERT_TRUE(result.completed) << result.error;
    folders.push_back((root / ("rate-" + std::to_string(rate))).string());
    write_outputs(scenario, result, folders.back());
  }
  std::vector<RunFolder> runs;
  for (const std::string& f : folders) runs.push_back(read_run_folder(f));
  const nlohmann::json table = overlay_table(runs);
  const auto column = [&](const std::string& name) {
    const auto& cs = table["columns"];
    const auto at = std::find(cs.begin(), cs.end(), name);
    EXPECT_NE(at, cs.end()) << name;
    return static_cast<std::size_t>(at - cs.begin());
  };
  const double tip_tilt = 0.20310;  // rad: the static prediction with the ankle's compliance
  for (std::size_t r = 0; r < 2; ++r) {
    const auto& row = table["rows"][r];
    EXPECT_EQ(row[column("support lost by")], "heel");
    EXPECT_NEAR(row[column("support lost at [s]")].get<double>() * rates[r], tip_tilt, 2e-4)
        << "run " << runs[r].label;
    EXPECT_EQ(row[column("least heel.normal [N]")].get<double>(), 0.0);
    EXPECT_GT(row[column("least toe.normal [N]")].get<double>(), 0.0);
  }
  // the page holds both runs' columns
  const fs::path page = root / "overlay.html";
  write_overlay_report(runs, page.string());
  std::ifstream in(page);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"rate-0.010000\""), std::string::npos);
  EXPECT_NE(text.find("\"rate-0.020000\""), std::string::npos);
}

TEST(OverlayReport, AFolderWithoutARunIsAnInputErrorNamingIt) {
  const fs::path empty = scratch("empty");
  fs::create_directories(empty);
  try {
    read_run_folder(empty.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no summary.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_run_folder((empty / "missing").string()), InputError);
  // a sweep's folder is named as one, with where its kept runs are
  std::ofstream((empty / "sweep.csv").string()) << "run\n";
  try {
    read_run_folder(empty.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds a sweep (sweep.csv), not a run"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("runs/run-<index>"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sepdyn
