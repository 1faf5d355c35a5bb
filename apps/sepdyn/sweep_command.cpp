// sepdyn sweep: one scenario over a grid of field values, the runs on a worker pool, one row of
// sweep.csv each.

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>

#include "command_support.hpp"
#include "commands.hpp"
#include "mpi_sweep.hpp"
#include <nlohmann/json.hpp>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/sweep_report.hpp"
#include "sepdyn/study/sweep.hpp"

namespace cli {
namespace {

// the scenario file's text as a 64-bit FNV-1a hash, so that a resumed sweep knows it runs the
// same scenario (a file edited between the two would mix two scenarios' rows in one table)
std::string text_digest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 14695981039346656037ull;
  for (char c; in.get(c);) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

// sweep.json: the sweep as resolved, written before its first run
nlohmann::json sweep_json(const sepdyn::SweepSpec& spec, int ranks) {
  nlohmann::json j;
  j["sepdyn"] = SEPDYN_VERSION_TEXT;
  j["file"] = spec.file;
  j["file_digest"] = text_digest(spec.file);
  j["sets"] = spec.sets;
  j["grid"] = nlohmann::json::array();
  for (const auto& a : spec.grid)
    j["grid"].push_back({{"path", a.path}, {"from", a.from}, {"to", a.to}, {"count", a.count}});
  j["random"] = nlohmann::json::array();
  for (const auto& a : spec.random) {
    nlohmann::json r = {{"path", a.path}, {"distribution", a.distribution}};
    if (a.distribution == "list") {
      r["values"] = a.values;
    } else {
      r["parameters"] = {a.a, a.b};
    }
    j["random"].push_back(r);
  }
  j["samples"] = spec.random.empty() ? 1 : spec.samples;
  j["seed"] = spec.seed;
  j["latin_hypercube"] = spec.latin_hypercube;
  j["fixed_seeds"] = spec.fixed_seeds;
  j["seeds_drawn_per_run"] = sepdyn::sweep_seed_paths(spec);
  j["metrics"] = nlohmann::json::array();
  for (const auto& m : spec.metrics) j["metrics"].push_back(m.name());
  j["keep"] = {{"first", spec.keep_first}, {"if", spec.keep_if}, {"folder", "runs"}};
  j["keep_if_variables"] = sepdyn::sweep_keep_variables(spec);
  j["runs"] = sepdyn::sweep_size(spec);
  j["threads_per_rank"] = spec.threads;
  j["ranks"] = ranks;
  return j;
}

void write_sweep_json(const nlohmann::json& j, const std::string& path) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw sepdyn::InputError("output file '" + path + "': cannot be written");
}

// --resume continues the folder's sweep only: the fields of its sweep.json that decide which runs
// there are and what each computes must be this sweep's (what is kept, the threads and the ranks
// may differ). Nothing to check without one.
void check_resumes_same_sweep(const nlohmann::json& now, const std::string& path) {
  std::ifstream in(path);
  if (!in) return;
  nlohmann::json before;
  try {
    before = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw sepdyn::InputError("output file '" + path +
                             "': is not a sweep.json; pass --force to replace the folder's sweep");
  }
  for (const char* field :
       {"file_digest", "sets", "grid", "random", "samples", "seed", "latin_hypercube",
        "fixed_seeds", "seeds_drawn_per_run", "metrics", "runs"}) {
    const nlohmann::json was = before.contains(field) ? before[field] : nlohmann::json();
    if (was == now[field]) continue;
    const std::string what = std::string(field) == "file_digest"
                                 ? std::string("it ran another text of the scenario file")
                                 : "its " + std::string(field) + " is " + was.dump() +
                                       ", this one's " + now[field].dump();
    throw sepdyn::InputError("output folder '" +
                             std::filesystem::path(path).parent_path().string() +
                             "': holds another sweep (" + what +
                             "); resume it with the same scenario and arguments, or pass --force "
                             "to replace it");
  }
}

}  // namespace

int sweep(const std::string& file,
          const OutputFolder& output,
          const std::vector<std::string>& sets,
          const SweepOptions& options) {
  if (file.empty()) throw sepdyn::InputError("sweep: a scenario file is required");
  sepdyn::SweepSpec spec;
  spec.file = file;
  spec.sets = sets;
  spec.threads = options.threads;
  for (const std::string& g : options.grid)
    spec.grid.push_back(sepdyn::parse_parameter_axis("--grid", g));
  for (const std::string& r : options.random)
    spec.random.push_back(sepdyn::parse_random_axis("--random", r));
  if (spec.grid.empty() && spec.random.empty())
    throw sepdyn::InputError(
        "sweep: give at least one --grid PATH=FROM:TO:COUNT or --random PATH=DIST");
  if (options.samples > 0 && spec.random.empty())
    throw sepdyn::InputError("--samples = " + std::to_string(options.samples) +
                             ": it draws the --random axes, and none is given");
  spec.samples = options.samples > 0 ? static_cast<std::size_t>(options.samples) : 100;
  spec.seed = options.seed;
  spec.latin_hypercube = options.lhs;
  spec.fixed_seeds = options.fixed_seeds;
  spec.keep_first = static_cast<std::size_t>(options.keep);
  spec.keep_if = options.keep_if;
  if (options.lhs && spec.random.empty())
    throw sepdyn::InputError("--lhs: it stratifies the --random axes, and none is given");
  for (const std::string& m : options.metrics)
    spec.metrics.push_back(sepdyn::parse_sweep_metric("--metrics", m));
  sepdyn::add_standard_metrics(spec);
  sepdyn::check_sweep(spec);
  const sepdyn::ScenarioFile scenario = load(file, sets);
  // under mpirun or srun: every rank has built the same spec; rank 0 alone owns the folder
  std::unique_ptr<MpiWorld> world;
#ifdef SEPDYN_WITH_MPI
  if (launched_as_mpi_ranks()) {
    world = std::make_unique<MpiWorld>();
    std::string args = file;
    for (const auto* list : {&sets, &options.grid, &options.random, &options.metrics})
      for (const std::string& a : *list) args += "\n" + a;
    args += "\n" + std::to_string(spec.samples) + " " + std::to_string(spec.seed) +
            (spec.latin_hypercube ? " lhs" : "") + (spec.fixed_seeds ? " fixed" : "") + " keep " +
            std::to_string(spec.keep_first) + " " + spec.keep_if;
    char hash[32];
    std::snprintf(hash, sizeof hash, "%016zx", std::hash<std::string>{}(args));
    world->check_same_sweep("sepdyn " SEPDYN_VERSION_TEXT " sweep of " +
                            std::to_string(sepdyn::sweep_size(spec)) + " runs, arguments " + hash);
  }
#endif
  const bool root = !world || world->rank() == 0;
  // --resume continues the folder's sweep.csv; otherwise the folder must be free (or --force)
  OutputFolder folder = output;
  std::string out_dir =
      folder.path.empty() ? "out/" + scenario.scenario.name + "-sweep" : folder.path;
  std::string csv = out_dir + "/sweep.csv";
  std::set<std::size_t> done;
  std::string refused;
  const nlohmann::json resolved = sweep_json(spec, world ? world->size() : 1);
  try {
    if (root && options.resume) {
      std::filesystem::create_directories(out_dir);
      check_resumes_same_sweep(resolved, out_dir + "/sweep.json");
      sepdyn::check_resumable(spec, csv);
      done = sepdyn::runs_in_sweep_csv(csv);
    } else if (root) {
      folder.path = out_dir;
      out_dir = results_folder(folder, scenario, "-sweep");
      csv = out_dir + "/sweep.csv";
      std::error_code ignored;
      if (folder.force) {  // sepdyn's own files of the earlier sweep, and nothing else
        std::filesystem::remove(csv, ignored);
        std::filesystem::remove(out_dir + "/sweep.json", ignored);
        std::filesystem::remove(out_dir + "/report.html", ignored);
        std::filesystem::remove_all(out_dir + "/runs", ignored);
      }
      if (std::filesystem::exists(csv)) {
        throw sepdyn::InputError("output folder '" + out_dir +
                                 "': holds an earlier sweep (sweep.csv); pass --resume to "
                                 "continue it or --force to replace it");
      }
    }
  } catch (const sepdyn::InputError& e) {
    if (!world) throw;
    refused = e.what();
  }
  if (world) {
    world->share_verdict(refused);  // every rank stops, or none
    out_dir = world->broadcast(out_dir);
  }
  spec.keep_folder = out_dir + "/runs";
  if (root) write_sweep_json(resolved, out_dir + "/sweep.json");
  spec.interrupt = &handle_interrupts();
  const std::size_t total = sepdyn::sweep_size(spec);
  const auto start = std::chrono::steady_clock::now();
  std::mutex print;
  std::size_t first_done = done.size();
  const bool terminal = isatty(2);
  double last_line = 0.0;  // s from the start, of the last plain line
  const auto progress = [&](std::size_t n, std::size_t all) {
    if (options.quiet) return;
    std::lock_guard<std::mutex> lock(print);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = s > 0 ? static_cast<double>(n - first_done) / s : 0.0;
    const double eta = rate > 0 ? static_cast<double>(all - n) / rate : 0.0;
    if (terminal) {
      std::fprintf(stderr, "\rsepdyn: sweep %zu / %zu runs, %.1f runs/s, %.0f s left   ", n, all,
                   rate, eta);
      if (n == all) std::fprintf(stderr, "\n");
    } else if (n == all || (n * 10) / all != ((n - 1) * 10) / all || s - last_line >= 60.0) {
      // a log's line each tenth of the runs, and each minute between (a long sweep's log shows
      // that it goes on)
      last_line = s;
      std::fprintf(stderr, "sepdyn: sweep %zu / %zu runs, %.1f runs/s, %.0f s left\n", n, all, rate,
                   eta);
    }
  };
  // each row on disk as its run finishes (a sweep killed outright keeps them), in run order at
  // the end (docs/sweeps.md)
  std::unique_ptr<sepdyn::SweepCsv> table;
  if (root) table = std::make_unique<sepdyn::SweepCsv>(spec, csv, options.resume);
  const auto add_row = [&](const sepdyn::SweepRow& r) { table->add(r); };
  std::vector<sepdyn::SweepRow> rows;
  try {
    if (world) {
#ifdef SEPDYN_WITH_MPI
      sepdyn::check_sweep(spec);
      std::vector<std::size_t> todo;
      for (std::size_t i = 0; i < total; ++i)
        if (!done.count(i)) todo.push_back(i);
      rows = mpi_sweep(
          *world, spec, todo, [&](std::size_t n) { progress(n + done.size(), total); }, add_row);
      if (!root) return kOk;  // rank 0 writes the table
      sepdyn::check_not_all_invalid(rows, todo.size());
#endif
    } else {
      rows = sepdyn::run_sweep(spec, done, progress, add_row);
    }
  } catch (const sepdyn::InputError&) {
    // the sweep itself is bad input (every run invalid): no table of it, so that the corrected
    // sweep may use the folder; a resumed table keeps the rows it had
    if (table && done.empty()) {
      table.reset();
      std::filesystem::remove(csv);
    } else if (table) {
      table->put_in_run_order();
    }
    throw;
  } catch (...) {
    if (table) table->put_in_run_order();  // what finished stays, in order
    throw;
  }
  if (terminal && !options.quiet && done.size() + rows.size() < total) std::fprintf(stderr, "\n");
  table->put_in_run_order();
  sepdyn::write_sweep_report(out_dir);  // from the whole table, resumed parts included
  std::size_t failed = 0;
  for (const auto& r : rows) failed += r.status == "failed" || r.status == "invalid";
  std::printf("sweep: %zu runs of %zu written to %s (%zu failed or invalid%s)\n", rows.size(),
              total, csv.c_str(), failed,
              done.empty() ? "" : (", " + std::to_string(done.size()) + " done before").c_str());
  if (spec.interrupt->load()) {
    std::cerr << "sepdyn: sweep interrupted by signal " << interrupting_signal() << "; the "
              << rows.size() << " runs finished are in " << csv << " (continue with --resume)\n";
    return 128 + interrupting_signal();
  }
  return kOk;
}

}  // namespace cli
