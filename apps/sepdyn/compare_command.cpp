#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "command_support.hpp"
#include "commands.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/run_outputs.hpp"

namespace cli {

int compare(const std::string& file,
            const OutputFolder& output,
            const std::vector<std::string>& sets,
            const sepdyn::ReductionGrid& grid,
            bool quiet) {
  if (file.empty()) throw sepdyn::InputError("compare: a scenario file is required");
  const sepdyn::ScenarioFile scenario = sepdyn::load_scenario(file, sets);
  const std::string out_dir = results_folder(output, scenario, "-compare");  // before the work
  const auto start = std::chrono::steady_clock::now();
  const sepdyn::ReductionStudy study =
      sepdyn::compare_reduction(file, sets, grid, [&](double done, double total) {
        if (!quiet && isatty(2)) {
          const double s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::fprintf(stderr, "\rsepdyn: dynamic run %.0f / %.0f (%.1f s)", done, total, s);
          if (done == total) std::fprintf(stderr, "\n");
        }
      });
  const sepdyn::SimulationResult prescribed = sepdyn::run(scenario.scenario);
  const nlohmann::json json = sepdyn::reduction_json(study);
  auto written = sepdyn::write_outputs(scenario, prescribed, out_dir, {{"compare", json}});
  const std::string csv = out_dir + "/compare.csv", js = out_dir + "/compare.json";
  sepdyn::write_reduction_csv(study, csv);
  std::ofstream(js) << json.dump(2) << "\n";
  std::printf("%12s %12s %16s %16s %14s %10s %10s\n", "inertia", "gain", "max_err_th_rad",
              "max_err_force_N", "tracking_err", "wall_s", "rhs_evals");
  for (const auto& r : study.rows) {
    std::printf("%12.3g %12.3g %16.3e %16.3e %14.3e %10.4f %10ld%s\n", r.inertia, r.gain,
                r.max_angle_error, r.max_force_error, r.tracking_error, r.wall_time,
                r.rhs_evaluations, r.completed ? "" : "  (failed)");
  }
  std::printf("prescribed: %.4f s, %ld right-hand sides\n", study.prescribed_wall_time,
              study.prescribed_rhs_evaluations);
  if (!quiet)
    std::cerr << "sepdyn: wrote " << csv << " " << js << " and " << out_dir << "/report.html\n";
  return kOk;
}

}  // namespace cli
