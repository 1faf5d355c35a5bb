// Sweeps: each row is the run it names (run alone with its `set`, it gives the same numbers), the
// rows do not depend on the number of workers, a failing or invalid run is a row, and a resumed
// sweep ends with the table a whole one gives.

#include "sepdyn/study/sweep.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/sweep_report.hpp"

namespace sepdyn {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kCase1 = std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case1.yaml";

SweepSpec case1_grid(int threads) {
  SweepSpec spec;
  spec.file = kCase1;
  spec.sets = {"simulation.end_time=2"};
  spec.grid = {parse_parameter_axis("--grid", "controller.kp=100:700:3"),
               parse_parameter_axis("--grid", "controller.kd=20:40:2")};
  spec.metrics = {parse_sweep_metric("--metrics", "th1:max"),
                  parse_sweep_metric("--metrics", "foot2.normal:min")};
  spec.threads = threads;
  return spec;
}

std::vector<std::string> split_set(const std::string& set) {
  std::vector<std::string> out;
  std::istringstream in(set);
  for (std::string word; in >> word;)
    if (word != "--set") out.push_back(word);
  return out;
}

TEST(Sweep, EachRowIsTheRunItsSetReproduces) {
  const SweepSpec spec = case1_grid(2);
  const std::vector<SweepRow> rows = run_sweep(spec);
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SweepRow& r = rows[i];
    EXPECT_EQ(r.run, i) << "grid order";
    // the first axis slowest: kp = 100, 100, 400, 400, 700, 700; kd = 20, 40, ...
    EXPECT_EQ(r.values[0], 100.0 + 300.0 * static_cast<double>(i / 2));
    EXPECT_EQ(r.values[1], i % 2 ? 40.0 : 20.0);
    std::vector<std::string> sets = spec.sets;
    for (const std::string& s : split_set(r.set)) sets.push_back(s);
    const ScenarioFile alone = load_scenario(kCase1, sets);
    const SimulationResult direct = run(alone.scenario);
    ASSERT_EQ(r.status, direct.completed ? "completed" : "failed") << r.message;
    const Trajectory& tr = direct.trajectory;
    EXPECT_EQ(r.end_time, tr.at(tr.num_rows() - 1, 0));
    double th1_max = -INFINITY, n2_min = INFINITY;
    for (std::size_t k = 0; k < tr.num_rows(); ++k) {
      th1_max = std::max(th1_max, tr.at(k, "th1"));
      n2_min = std::min(n2_min, tr.at(k, "foot2.normal"));
    }
    EXPECT_EQ(r.metrics[0], th1_max) << r.set;
    EXPECT_EQ(r.metrics[1], n2_min) << r.set;
    if (!direct.events.empty()) {
      EXPECT_EQ(r.first_event_time, direct.events.front().time);
    }
  }
}

// The least normal force of a row is its supports': the standing person's knee stop (a contact
// between the shank and the thigh) never closes, and over every contact the column would read 0
// in every run. Heel and toe are on the base.
TEST(Sweep, TheLeastNormalForceIsTheSupports) {
  SweepSpec spec;
  spec.file = std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/strategy-ankle.yaml";
  spec.sets = {"simulation.end_time=1"};
  spec.grid = {parse_parameter_axis("--grid", "simulation.output_interval=0.01:0.02:2")};
  spec.threads = 1;
  const std::vector<SweepRow> rows = run_sweep(spec);
  ASSERT_EQ(rows.size(), 2u);
  for (const SweepRow& r : rows) {
    std::vector<std::string> sets = spec.sets;
    for (const std::string& s : split_set(r.set)) sets.push_back(s);
    const SimulationResult direct = run(load_scenario(spec.file, sets).scenario);
    const Trajectory& tr = direct.trajectory;
    double least = INFINITY, stop_largest = 0.0;
    for (std::size_t k = 0; k < tr.num_rows(); ++k) {
      least = std::min({least, tr.at(k, "heel.normal"), tr.at(k, "toe.normal")});
      stop_largest = std::max(stop_largest, tr.at(k, "knee_stop.normal"));
    }
    EXPECT_EQ(stop_largest, 0.0) << "the stop closed: the test no longer shows the point";
    EXPECT_GT(least, 100.0);
    EXPECT_EQ(r.min_normal, least) << r.set;
  }
}

// one column of a kept timeseries.csv (its numbers read back to the run's doubles exactly)
std::vector<double> csv_column(const std::filesystem::path& path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::size_t index = 0;
  std::istringstream header(line);
  for (std::string field; std::getline(header, field, ',') && field != name;) ++index;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string field;
    for (std::size_t k = 0; k <= index; ++k) std::getline(row, field, ',');
    out.push_back(std::strtod(field.c_str(), nullptr));
  }
  return out;
}

// A row's standard figures are the numbers summary.json gives for its run, and they read as the
// physics says: a stiffer hip holds the torso nearer upright (a smaller excursion and final lean),
// the platform's drive works only through its peak, and the legs, held upright by the stance, do
// not move at all.
TEST(Sweep, TheStandardFiguresAreTheSummarysSettleTimesExcursionsFinalValuesAndPeakDrive) {
  SweepSpec spec;
  spec.file = kCase1;
  spec.grid = {parse_parameter_axis("--grid", "controller.kp=300:700:3")};
  spec.metrics = {parse_sweep_metric("--metrics", "th1:final"),
                  parse_sweep_metric("--metrics", "foot2.normal:min")};
  spec.threads = 2;
  add_standard_metrics(spec);
  std::vector<std::string> names;
  for (const SweepMetric& m : spec.metrics) names.push_back(m.name());
  // th1:final asked for is the standard one, kept once in its place
  EXPECT_EQ(names,
            (std::vector<std::string>{"th1:settle", "th1:excursion", "th1:final", "th2:settle",
                                      "th2:excursion", "th2:final", "th3:settle", "th3:excursion",
                                      "th3:final", "base.beta.drive:peak", "foot2.normal:min"}));
  // a column the runs do not record is refused before any run, naming the ones there are
  SweepSpec unknown = spec;
  unknown.metrics = {parse_sweep_metric("--metrics", "th9:max")};
  EXPECT_THAT([&] { add_standard_metrics(unknown); },
              ThrowsMessage<InputError>(AllOf(
                  HasSubstr("--metrics = th9:max: 'th9' is no column of the runs' time series"),
                  HasSubstr("th1, th2, th3"))));
  const auto dir = std::filesystem::temp_directory_path() / "sepdyn_sweep_standard";
  std::filesystem::remove_all(dir);
  spec.keep_first = 3;
  spec.keep_folder = dir.string();
  const std::vector<SweepRow> rows = run_sweep(spec);
  ASSERT_EQ(rows.size(), 3u);
  for (const SweepRow& r : rows) {
    const auto run_dir = dir / ("run-" + std::to_string(r.run));
    std::ifstream in(run_dir / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    for (const char* angle : {"th1", "th2", "th3"}) {
      const std::size_t k = static_cast<std::size_t>(angle[2] - '1') * 3;
      const nlohmann::json& settle = summary["settle_time_s"][angle];
      if (settle.is_null()) {
        EXPECT_TRUE(std::isnan(r.metrics[k])) << angle;
      } else {
        EXPECT_EQ(r.metrics[k], settle.get<double>()) << angle;
      }
      EXPECT_EQ(r.metrics[k + 1], summary["max_excursion_rad"][angle].get<double>()) << angle;
      EXPECT_EQ(r.metrics[k + 2], summary["final"][angle].get<double>()) << angle;
    }
    EXPECT_EQ(r.metrics[9], summary["base"]["beta"]["peak_drive"].get<double>());
    // the figures from the kept time series, independently
    const std::vector<double> th1 = csv_column(run_dir / "timeseries.csv", "th1"),
                              drive = csv_column(run_dir / "timeseries.csv", "base.beta.drive");
    ASSERT_EQ(th1.size(), 1001u);
    double excursion = 0.0, peak = 0.0;
    for (std::size_t i = 0; i < th1.size(); ++i) {
      excursion = std::max(excursion, std::abs(th1[i] - th1.front()));
      if (std::abs(drive[i]) > std::abs(peak)) peak = drive[i];
    }
    EXPECT_EQ(r.metrics[1], excursion);
    EXPECT_EQ(r.metrics[9], peak);
    // the drive's work at 1 rad/s is the time integral of its load, within the peak's bound
    EXPECT_LE(std::abs(summary["energy"]["work_drive_J"].get<double>()), std::abs(peak) * 10.0);
    // the legs stay where the stance holds them, and do not settle: nothing moved. Their
    // constrained rates are round-off (about 1e-13 rad/s), and 10 s of them move the legs by
    // less than 1e-12 rad
    EXPECT_LT(r.metrics[4], 1e-12);
    EXPECT_LT(r.metrics[7], 1e-12);
    EXPECT_TRUE(std::isnan(r.metrics[3]) && std::isnan(r.metrics[6]));
    EXPECT_GT(r.metrics[0], 0.3);  // the torso's lean settles, within the 10 s
    EXPECT_LT(r.metrics[0], 2.0);
  }
  // a stiffer hip: less lean on the way and at the end
  EXPECT_GT(rows[0].metrics[1], rows[1].metrics[1]);
  EXPECT_GT(rows[1].metrics[1], rows[2].metrics[1]);
  EXPECT_GT(rows[0].metrics[2], rows[1].metrics[2]);
  EXPECT_GT(rows[1].metrics[2], rows[2].metrics[2]);
  std::filesystem::remove_all(dir);
}

TEST(Sweep, TheRowsDoNotDependOnTheNumberOfWorkers) {
  const std::vector<SweepRow> one = run_sweep(case1_grid(1)), two = run_sweep(case1_grid(2));
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].set, two[i].set);
    EXPECT_EQ(one[i].metrics, two[i].metrics);
    EXPECT_EQ(one[i].energy_residual, two[i].energy_residual);
  }
}

// A worker keeps its last run's system while the runs change only their start (the `initial`
// section), and builds one otherwise; a row is its run alone either way, to the bit.
TEST(Sweep, AWorkerKeepsItsSystemWhileOnlyTheStartChanges) {
  const auto sweep = [](const std::vector<std::string>& axes, int threads) {
    SweepSpec spec;
    spec.file = kCase1;
    spec.sets = {"simulation.end_time=2", "initial.project=true"};
    for (const std::string& a : axes) spec.grid.push_back(parse_parameter_axis("--grid", a));
    spec.metrics = {parse_sweep_metric("--metrics", "th1:max"),
                    parse_sweep_metric("--metrics", "th1d:final")};
    spec.threads = threads;
    std::vector<std::size_t> all(sweep_size(spec));
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    SweepRunner runner(spec);
    std::vector<SweepRow> rows = runner.run(all);
    return std::make_pair(std::move(rows), runner.systems_built());
  };
  const std::string start = "initial.qd.th1=-0.3:0.3:5";
  const auto [started, built_once] = sweep({start}, 1);
  EXPECT_EQ(built_once, 1u);
  const auto [gains, built_each] = sweep({"controller.kp=300:700:5"}, 1);
  EXPECT_EQ(built_each, 5u);
  // the gain the slower axis: a system per gain, its starts on it
  const auto [both, built_per_gain] = sweep({"controller.kp=300:700:2", start}, 1);
  EXPECT_EQ(built_per_gain, 2u);
  ASSERT_EQ(both.size(), 10u);
  for (const SweepRow& r : both) {
    ASSERT_EQ(r.status, "completed") << r.message;
    std::vector<std::string> sets = {"simulation.end_time=2", "initial.project=true"};
    for (const std::string& s : split_set(r.set)) sets.push_back(s);
    const SimulationResult alone = run(load_scenario(kCase1, sets).scenario);
    const Trajectory& tr = alone.trajectory;
    double th1_max = -INFINITY, least = INFINITY;
    for (std::size_t k = 0; k < tr.num_rows(); ++k) {
      th1_max = std::max(th1_max, tr.at(k, "th1"));
      least = std::min({least, tr.at(k, "foot2.normal"), tr.at(k, "foot3.normal")});
    }
    EXPECT_EQ(r.metrics[0], th1_max) << r.set;
    EXPECT_EQ(r.metrics[1], tr.at(tr.num_rows() - 1, "th1d")) << r.set;
    EXPECT_EQ(r.min_normal, least) << r.set;
  }
  // the starts differ: the kept system ran each one's
  EXPECT_NE(started.front().metrics[1], started.back().metrics[1]);
  // and on two workers, each keeping its own
  const auto [two, built_by_two] = sweep({start}, 2);
  EXPECT_LE(built_by_two, 2u);
  for (std::size_t i = 0; i < two.size(); ++i) EXPECT_EQ(two[i].metrics, started[i].metrics);
}

TEST(Sweep, AFailingOrInvalidRunIsARowAndTheSweepGoesOn) {
  SweepSpec spec = case1_grid(2);
  spec.grid = {parse_parameter_axis("--grid", "simulation.rtol=-1:1:3")};
  const std::vector<SweepRow> rows = run_sweep(spec);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].status, "invalid");
  EXPECT_THAT(rows[0].message, HasSubstr("simulation.rtol = -1: must be > 0"));
  EXPECT_EQ(rows[2].status, "completed");
  spec.grid = {parse_parameter_axis("--grid", "simulation.max_steps=1:2:2")};
  for (const SweepRow& r : run_sweep(spec)) {
    EXPECT_EQ(r.status, "failed");
    EXPECT_THAT(r.message, HasSubstr("steps"));
  }
  // a field swept twice, or swept and set, is refused: the table would show values its runs did
  // not use (the last of them wins)
  SweepSpec twice = case1_grid(1);
  twice.grid = {parse_parameter_axis("--grid", "controller.kp=300:400:2"),
                parse_parameter_axis("--grid", "controller.kp=500:600:2")};
  EXPECT_THAT([&] { run_sweep(twice); },
              ThrowsMessage<InputError>(
                  HasSubstr("--grid = controller.kp: is already an axis of the sweep (--grid)")));
  twice.grid.pop_back();
  twice.random = {parse_random_axis("--random", "controller.kp=uniform:1:2")};
  EXPECT_THAT([&] { run_sweep(twice); },
              ThrowsMessage<InputError>(
                  HasSubstr("--random = controller.kp: is already an axis of the sweep (--grid)")));
  twice.random.clear();
  twice.sets.push_back("controller.kp=100");
  EXPECT_THAT([&] { run_sweep(twice); },
              ThrowsMessage<InputError>(
                  HasSubstr("--set = controller.kp=100: controller.kp is an axis of the sweep "
                            "(--grid), which sets it in every run")));
  // a path that does not exist makes every run invalid: the sweep's own input error
  spec.grid = {parse_parameter_axis("--grid", "controller.kpp=1:2:2")};
  EXPECT_THAT([&] { run_sweep(spec); },
              ThrowsMessage<InputError>(HasSubstr("every run of the sweep is invalid")));
  EXPECT_THAT([] { parse_sweep_metric("--metrics", "th1:median"); },
              ThrowsMessage<InputError>(HasSubstr(
                  "th1:median: expected COLUMN:STATISTIC, the statistic min, max, final, peak")));
}

TEST(Sweep, AResumedSweepEndsWithTheWholeSweepsTable) {
  const SweepSpec spec = case1_grid(2);
  const auto dir = std::filesystem::temp_directory_path() / "sepdyn_sweep_test";
  std::filesystem::create_directories(dir);
  const std::string whole = (dir / "whole.csv").string(), part = (dir / "part.csv").string();
  const std::vector<SweepRow> rows = run_sweep(spec);
  write_sweep_csv(spec, rows, whole);
  {
    // an interrupted sweep: its first four rows, as the command writes them
    SweepCsv table(spec, part, false);
    for (std::size_t k = 0; k < 4; ++k) table.add(rows[k]);
    table.put_in_run_order();
  }
  const std::set<std::size_t> done = runs_in_sweep_csv(part);
  EXPECT_EQ(done, (std::set<std::size_t>{0, 1, 2, 3}));
  // only the same sweep continues the table: other metrics would shift every later column
  EXPECT_NO_THROW(check_resumable(spec, part));
  EXPECT_NO_THROW(check_resumable(spec, (dir / "none.csv").string()));
  SweepSpec other = spec;
  other.metrics.pop_back();
  EXPECT_THAT([&] { check_resumable(other, part); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("part.csv': holds another sweep's table"),
                                              HasSubstr("th1:max,foot2.normal:min,message"),
                                              HasSubstr("--force"))));
  const std::vector<SweepRow> rest = run_sweep(spec, done);
  ASSERT_EQ(rest.size(), 2u);
  SweepCsv resumed(spec, part, true);
  for (const SweepRow& r : rest) resumed.add(r);
  resumed.put_in_run_order();
  const auto text = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    std::string t = s.str();
    // the wall times differ between runs: compare every other column
    std::string out;
    std::istringstream lines(t);
    for (std::string line; std::getline(lines, line);) {
      std::vector<std::string> f;
      std::istringstream cells(line);
      for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
      if (f.size() > 10) f[10] = "";
      for (const auto& c : f) out += c + ",";
      out += "\n";
    }
    return out;
  };
  EXPECT_EQ(text(part), text(whole));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sepdyn

namespace sepdyn {
namespace {

// the sea-heave deck for 10 s, twice at the same grid value: only the sea's seed tells them apart
SweepSpec sea_twice() {
  SweepSpec spec;
  spec.file = std::string(SEPDYN_SOURCE_DIR) + "/examples/deck/sea-heave.yaml";
  spec.sets = {"simulation.end_time=10"};
  spec.random = {parse_random_axis("--random", "controller.gains[0].kp=list:1500")};
  spec.samples = 2;
  spec.seed = 11;
  spec.metrics = {parse_sweep_metric("--metrics", "heel.normal:max")};
  spec.threads = 2;
  return spec;
}

// sweep.csv as the command writes it: a row on disk as each run finishes (in whatever order the
// workers finish), a last line a kill cut short dropped on resume, and the table in run order at
// the end, equal to one written whole
TEST(Sweep, TheTableOnDiskKeepsEveryFinishedRunAndEndsInRunOrder) {
  const SweepSpec spec = case1_grid(2);
  const std::vector<SweepRow> rows = run_sweep(spec);
  ASSERT_EQ(rows.size(), 6u);
  const auto dir = std::filesystem::temp_directory_path() / "sepdyn_sweep_csv_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string whole = (dir / "whole.csv").string(), part = (dir / "part.csv").string();
  write_sweep_csv(spec, rows, whole);
  const auto text = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  {
    SweepCsv table(spec, part, false);
    for (const std::size_t k : {4, 1, 5}) table.add(rows[k]);
    // killed here: three rows on disk, and half of a fourth
  }
  { std::ofstream(part, std::ios::app) << "2,400,20,compl"; }
  EXPECT_EQ(runs_in_sweep_csv(part), (std::set<std::size_t>{1, 4, 5}));
  SweepCsv resumed(spec, part, true);
  for (const std::size_t k : {3, 0, 2}) resumed.add(rows[k]);
  resumed.put_in_run_order();
  EXPECT_EQ(text(part), text(whole));
  EXPECT_FALSE(std::filesystem::exists(part + ".sorting"));
  std::filesystem::remove_all(dir);
}

TEST(Sweep, EachRunDrawsItsOwnSeasAndNoiseFromTheSweepsSeed) {
  const SweepSpec spec = sea_twice();
  EXPECT_EQ(sweep_seed_paths(spec), std::vector<std::string>{"base.y.profile.seed"});
  // the same from the fields add_standard_metrics found, and none once an axis sets the seed
  SweepSpec resolved = spec;
  add_standard_metrics(resolved);
  ASSERT_TRUE(resolved.seed_fields);
  EXPECT_EQ(sweep_seed_paths(resolved), sweep_seed_paths(spec));
  resolved.grid.push_back(parse_parameter_axis("--grid", "base.y.profile.seed=1:2:2"));
  EXPECT_TRUE(sweep_seed_paths(resolved).empty());
  const std::vector<SweepRow> rows = run_sweep(spec);
  ASSERT_EQ(rows.size(), 2u);
  for (const SweepRow& r : rows) {
    ASSERT_EQ(r.status, "completed") << r.message;
    EXPECT_THAT(r.set, HasSubstr("--set base.y.profile.seed=" +
                                 std::to_string(run_seed(spec.seed, r.run, 0))));
    // the row is the run its set names: the same sea, the same loads
    std::vector<std::string> sets = spec.sets;
    for (const std::string& s : split_set(r.set)) sets.push_back(s);
    const SimulationResult alone = run(load_scenario(spec.file, sets).scenario);
    double most = -INFINITY;
    for (std::size_t i = 0; i < alone.trajectory.num_rows(); ++i)
      most = std::max(most, alone.trajectory.at(i, "heel.normal"));
    EXPECT_EQ(r.metrics[0], most) << r.set;
  }
  // two seas: the same person at the same gains feels different loads
  EXPECT_NE(run_seed(spec.seed, 0, 0), run_seed(spec.seed, 1, 0));
  EXPECT_NE(rows[0].metrics[0], rows[1].metrics[0]);
  // the seeds depend on the sweep's seed, not on the worker
  SweepSpec other = spec;
  other.seed = 12;
  EXPECT_NE(run_seed(other.seed, 0, 0), run_seed(spec.seed, 0, 0));
  EXPECT_LT(run_seed(spec.seed, 123456789, 3), 9'000'000'000'000'000ULL);
}

TEST(Sweep, FixedSeedsKeepTheScenariosOwnSea) {
  SweepSpec spec = sea_twice();
  spec.fixed_seeds = true;
  EXPECT_TRUE(sweep_seed_paths(spec).empty());
  const std::vector<SweepRow> rows = run_sweep(spec);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_THAT(rows[0].set, ::testing::Not(HasSubstr("seed")));
  // common random numbers: the same sea twice, the very same loads
  EXPECT_EQ(rows[0].metrics[0], rows[1].metrics[0]);
  // a seed the user sets is left as set
  spec.fixed_seeds = false;
  spec.sets.push_back("base.y.profile.seed=3");
  EXPECT_TRUE(sweep_seed_paths(spec).empty());
}

// the page carries the table's values, and a message's markup stays text inside its script
TEST(SweepReport, TheTablesValuesAreOnThePageAndAMessagesMarkupIsInert) {
  const auto dir = std::filesystem::temp_directory_path() / "sepdyn_sweep_report_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "sweep.csv") << "run,controller.kp,status,message,min_normal_N\n"
                                   << "0,300,ok,,12.5\n"
                                   << "1,700,failed,</script><b>x</b>,\n";
  std::ofstream(dir / "sweep.json")
      << R"({"file": "case.yaml", "grid": [{"path": "controller.kp"}]})";
  write_sweep_report(dir.string());
  std::ifstream in(dir / "report.html");
  const std::string page(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(page.find(R"("controller.kp":[300.0,700.0])"), std::string::npos);
  EXPECT_NE(page.find(R"("min_normal_N":[12.5,null])"), std::string::npos);
  EXPECT_NE(page.find(R"(<\/script><b>x<\/b>)"), std::string::npos);
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
  for (const char* marker : {"/*UPLOT_CSS*/", "/*UPLOT_JS*/", "/*SWEEP_DATA*/"})
    EXPECT_EQ(page.find(marker), std::string::npos) << marker;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sepdyn
