#include <cstdio>
#include <iostream>

#include "command_support.hpp"
#include "commands.hpp"

#include "sepdyn/io/run_outputs.hpp"
#include "sepdyn/io/study_file.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace cli {

int run(const std::string& file,
        const OutputFolder& output,
        const std::vector<std::string>& sets,
        bool quiet,
        bool allow_large) {
  if (!file.empty()) {
    if (const std::string text = scenario_text(file); sepdyn::is_study_text(text))
      return run_study(file, text, output, sets, quiet, allow_large);
  }
  sepdyn::ScenarioFile scenario = load(file, sets);
  if (allow_large) scenario.scenario.simulation.max_samples = 0.0;
  // a run refused (the sample limit, say) leaves the folder as it was
  sepdyn::check_simulation_options(*scenario.scenario.system, scenario.scenario.simulation);
  const std::string out_dir = results_folder(output, scenario, "");
  // the handlers before the folder says "running", so that a signal from then on is handled
  // SIGINT and SIGTERM end the run within its next step; the outputs are then written as usual,
  // marked interrupted
  scenario.scenario.simulation.interrupt = &handle_interrupts();
  sepdyn::mark_run_started(scenario, out_dir);  // before the run, not after it
  // the rows go to disk as the run records them (timeseries.csv.partial until the end)
  const std::unique_ptr<sepdyn::CsvStream> csv = sepdyn::open_csv_stream(scenario, out_dir);
  if (csv) {
    scenario.scenario.simulation.on_sample = [&csv](const sepdyn::Trajectory& tr) {
      csv->append_new_rows(tr);
    };
  }
  if (!quiet)
    std::cerr << "sepdyn: running " << scenario.source << ": " << scenario.scenario.description
              << "\n";
  sepdyn::SimulationResult result;
  {
    Progress progress(quiet);
    result = sepdyn::run(scenario.scenario, std::ref(progress));
  }
  const auto written =
      sepdyn::write_outputs(scenario, result, out_dir, nlohmann::json::object(), csv.get());
  const auto& tr = result.trajectory;
  if (tr.num_rows() > 0) {
    const std::size_t last = tr.num_rows() - 1;
    const auto& model = scenario.scenario.system->model();
    std::printf("t = %.3f s", tr.at(last, "time"));
    for (int k = 0; k < model.num_body_coordinates(); ++k) {
      const auto& c = model.coordinates()[k];
      if (c.is_angle) std::printf("  %s = %.6f rad", c.name.c_str(), tr.at(last, c.name));
    }
    std::printf("\n");
    for (const auto& c : scenario.scenario.system->contacts()) {
      const std::string& n = c.spec.name;
      const auto mode =
          static_cast<sepdyn::ContactMode>(static_cast<int>(tr.at(last, n + ".mode")));
      std::printf("%s: shear = %.3f N  normal = %.3f N  (%s)\n", n.c_str(),
                  tr.at(last, n + ".shear"), tr.at(last, n + ".normal"), to_string(mode));
    }
  }
  for (const auto& e : result.events) {
    std::printf("event: t = %.6f s  %s  %s (%s -> %s)%s\n", e.time, e.contact.c_str(),
                to_string(e.kind), to_string(e.from), to_string(e.to),
                e.at_start ? "  at the start" : "");
  }
  if (!quiet) {
    std::cerr << "sepdyn: " << tr.num_rows() << " samples (" << result.stats.steps << " steps, "
              << result.stats.model_evaluations << " model evaluations, " << result.wall_time * 1e3
              << " ms); wrote";
    for (const auto& w : written) std::cerr << " " << w;
    std::cerr << "\n";
  }
  if (!result.stopped_by.empty()) {
    std::printf("stopped: t = %.6f s  %s\n", tr.at(tr.num_rows() - 1, 0),
                result.stopped_by.c_str());
  }
  if (result.interrupted) {
    std::cerr << "sepdyn: " << result.error << " by signal " << interrupting_signal()
              << "; what was recorded is in " << out_dir << " (summary.json: interrupted)\n";
    return 128 + interrupting_signal();
  }
  if (!result.completed) {
    std::cerr << "sepdyn: simulation failed " << result.error
              << "; the samples recorded before the failure are kept in " << out_dir << "\n";
    return kSimulationFailed;
  }
  return kOk;
}

int check(const std::string& file, const std::vector<std::string>& sets, bool allow_large) {
  if (const std::string text = scenario_text(file); sepdyn::is_study_text(text))
    return check_study(file, text, sets, allow_large);
  sepdyn::ScenarioFile s = load(file, sets);
  if (allow_large) s.scenario.simulation.max_samples = 0.0;
  sepdyn::check_simulation_options(*s.scenario.system, s.scenario.simulation);
  const auto& model = s.scenario.system->model();
  std::printf("%s: valid\n  model %s: %d coordinates (", s.source.c_str(), model.name().c_str(),
              model.num_coordinates());
  for (int k = 0; k < model.num_coordinates(); ++k) {
    std::printf("%s%s", k ? ", " : "", model.coordinates()[k].name.c_str());
  }
  std::printf("), %d integrated\n",
              static_cast<int>(s.scenario.system->dynamic_coordinates().size()));
  std::printf("  contacts:");
  for (const auto& c : s.scenario.system->contacts())
    std::printf(" %s (%s)", c.spec.name.c_str(), to_string(c.spec.mode));
  std::printf("\n  controller: %s\n  simulation: %g s, %s, output every %g s\n",
              s.scenario.system->controller().describe().c_str(), s.scenario.simulation.end_time,
              to_string(s.scenario.simulation.integrator.kind),
              s.scenario.simulation.output_interval);
  return kOk;
}

}  // namespace cli
