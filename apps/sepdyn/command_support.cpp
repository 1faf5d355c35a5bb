#include "command_support.hpp"

#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

#include "builtin_scenarios.hpp"

#include "sepdyn/io/run_outputs.hpp"

namespace cli {
namespace {
std::atomic<bool> interrupted{false};
volatile std::sig_atomic_t signal_received = 0;
extern "C" void on_interrupt(int signal) {
  signal_received = signal;
  interrupted.store(true);
}
static_assert(std::atomic<bool>::is_always_lock_free);
}  // namespace

const std::atomic<bool>& handle_interrupts() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  return interrupted;
}

int interrupting_signal() {
  return static_cast<int>(signal_received);
}

sepdyn::ScenarioSpec load_spec(const std::string& file, const std::vector<std::string>& overrides) {
  if (file.empty()) {
    const auto& d = sepdyn::builtin::scenarios().front();
    return sepdyn::read_scenario_spec(d.text, d.path, overrides);
  }
  return sepdyn::load_scenario_spec(file, overrides);
}

sepdyn::ScenarioFile load(const std::string& file, const std::vector<std::string>& overrides) {
  sepdyn::ScenarioFile s = sepdyn::build_scenario(load_spec(file, overrides));
  // once per file and process: a sweep or a scan reloads it for every value, on any thread
  static std::mutex lock;
  static std::vector<std::string> said;
  const std::lock_guard<std::mutex> hold(lock);
  for (const std::string& w : s.warnings) {
    if (std::find(said.begin(), said.end(), w) != said.end()) continue;
    said.push_back(w);
    std::fprintf(stderr, "sepdyn: warning: %s\n", w.c_str());
  }
  return s;
}

std::string results_folder(const OutputFolder& folder,
                           const sepdyn::ScenarioFile& scenario,
                           const char* suffix) {
  std::string path = folder.path;
  if (path.empty()) {
    std::string name = scenario.scenario.name.empty() ? "scenario" : scenario.scenario.name;
    for (char& c : name) {
      const bool plain =
          std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
      if (!plain) c = '-';
    }
    if (name.find_first_not_of('.') == std::string::npos) name = "scenario";  // not . or ..
    path = "out/" + name + suffix;
  }
  sepdyn::prepare_output_folder(path, folder.force);
  return path;
}

std::string scenario_text(const std::string& file) {
  if (file.empty()) return sepdyn::builtin::scenarios().front().text;
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace cli
