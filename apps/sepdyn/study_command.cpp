#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command_support.hpp"
#include "commands.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/run_outputs.hpp"
#include "sepdyn/io/study_file.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace cli {
namespace {

std::vector<std::string> overrides_of(const sepdyn::StudyRun& run,
                                      const std::vector<std::string>& sets) {
  std::vector<std::string> out = run.overrides;
  out.insert(out.end(), sets.begin(), sets.end());
  return out;
}

// every run's scenario as the study and the command line set it, validated before any runs
void validate(const sepdyn::StudyFile& study,
              const std::vector<std::string>& sets,
              bool allow_large) {
  for (const sepdyn::StudyRun& run : study.runs) {
    try {
      sepdyn::ScenarioFile s = load(run.scenario, overrides_of(run, sets));
      if (allow_large) s.scenario.simulation.max_samples = 0.0;
      sepdyn::check_simulation_options(*s.scenario.system, s.scenario.simulation);
    } catch (const sepdyn::InputError& e) {
      throw sepdyn::InputError(study.source + ": run '" + run.label + "': " + e.what());
    }
  }
}

}  // namespace

int run_study(const std::string& file,
              const std::string& text,
              const OutputFolder& output,
              const std::vector<std::string>& sets,
              bool quiet,
              bool allow_large) {
  namespace fs = std::filesystem;
  const sepdyn::StudyFile study = sepdyn::parse_study(text, file);
  validate(study, sets, allow_large);
  const fs::path folder =
      output.path.empty() ? fs::path("out") / study.name : fs::path(output.path);
  const fs::path page = folder / "overlay.html";
  // a study's folder is never silently mixed: its page or any run's results refuse it
  if (!output.force) {
    if (fs::exists(page))
      throw sepdyn::InputError("output folder '" + folder.string() +
                               "': holds an earlier study (overlay.html); pass --force to "
                               "replace it, or choose another -o");
    for (const sepdyn::StudyRun& run : study.runs) {
      for (const std::string& own : sepdyn::own_output_files()) {
        if (fs::exists(folder / run.label / own))
          throw sepdyn::InputError("output folder '" + (folder / run.label).string() +
                                   "': holds the results of an earlier run (" + own +
                                   "); pass --force to replace them, or choose another -o");
      }
    }
  }
  if (!quiet)
    std::cerr << "sepdyn: study " << study.name << ": " << study.runs.size() << " runs into "
              << folder.string() << "\n";
  int worst = kOk;
  std::vector<std::string> folders;
  for (std::size_t i = 0; i < study.runs.size(); ++i) {
    const sepdyn::StudyRun& run = study.runs[i];
    std::printf("run %zu of %zu: %s\n", i + 1, study.runs.size(), run.label.c_str());
    std::fflush(stdout);
    const std::string dir = (folder / run.label).string();
    const int code =
        cli::run(run.scenario, {dir, true}, overrides_of(run, sets), true, allow_large);
    if (code >= 128) return code;  // interrupted: the runs so far are kept, no page
    worst = std::max(worst, code);
    folders.push_back(dir);
  }
  const int page_code = report(folders, page.string(), true, quiet);
  return std::max(worst, page_code);
}

int check_study(const std::string& file,
                const std::string& text,
                const std::vector<std::string>& sets,
                bool allow_large) {
  const sepdyn::StudyFile study = sepdyn::parse_study(text, file);
  validate(study, sets, allow_large);
  std::printf("%s: valid study '%s', %zu runs:\n", file.c_str(), study.name.c_str(),
              study.runs.size());
  for (const sepdyn::StudyRun& run : study.runs) {
    std::printf("  %s: %s", run.label.c_str(), run.scenario.c_str());
    for (const std::string& s : run.overrides) std::printf(" --set %s", s.c_str());
    std::printf("\n");
  }
  return kOk;
}

}  // namespace cli
