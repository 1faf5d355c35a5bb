#include "mpi_sweep.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>
#include <oneapi/tbb/info.h>

#include "sepdyn/common/error.hpp"

namespace cli {
namespace {

constexpr int kRowsTag = 1;  // worker -> rank 0: the rows of its last chunk (and a request)
constexpr int kWorkTag = 2;  // rank 0 -> worker: the next chunk's run indices (empty: done)
constexpr std::size_t kFingerprint = 512;

int announced_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE", "SLURM_NTASKS"}) {
    if (const char* v = std::getenv(name)) return std::atoi(v);
  }
  return 0;
}

nlohmann::json number(double v) {
  return std::isnan(v) ? nlohmann::json() : nlohmann::json(v);
}
double number(const nlohmann::json& j) {
  return j.is_null() ? NAN : j.get<double>();
}

std::string rows_text(const std::vector<sepdyn::SweepRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const sepdyn::SweepRow& r : rows) {
    nlohmann::json values = nlohmann::json::array(), metrics = nlohmann::json::array();
    for (const double v : r.values) values.push_back(number(v));
    for (const double v : r.metrics) metrics.push_back(number(v));
    out.push_back({r.run, values, r.set, r.status, r.message, number(r.end_time),
                   number(r.first_event_time), r.first_event, number(r.min_normal),
                   number(r.friction_needed), number(r.energy_residual), number(r.wall_time),
                   metrics});
  }
  return out.dump();  // doubles as the shortest text that reads back to them
}

std::vector<sepdyn::SweepRow> rows_of(const std::string& text) {
  std::vector<sepdyn::SweepRow> rows;
  for (const nlohmann::json& j : nlohmann::json::parse(text)) {
    sepdyn::SweepRow r;
    r.run = j[0].get<std::size_t>();
    for (const auto& v : j[1]) r.values.push_back(number(v));
    r.set = j[2].get<std::string>();
    r.status = j[3].get<std::string>();
    r.message = j[4].get<std::string>();
    r.end_time = number(j[5]);
    r.first_event_time = number(j[6]);
    r.first_event = j[7].get<std::string>();
    r.min_normal = number(j[8]);
    r.friction_needed = number(j[9]);
    r.energy_residual = number(j[10]);
    r.wall_time = number(j[11]);
    for (const auto& v : j[12]) r.metrics.push_back(number(v));
    rows.push_back(std::move(r));
  }
  return rows;
}

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive_text(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

std::vector<unsigned long long> receive_indices(int from) {
  MPI_Status status;
  MPI_Probe(from, kWorkTag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_UNSIGNED_LONG_LONG, &count);
  std::vector<unsigned long long> chunk(static_cast<std::size_t>(count));
  MPI_Recv(chunk.data(), count, MPI_UNSIGNED_LONG_LONG, from, kWorkTag, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return chunk;
}

}  // namespace

bool launched_as_mpi_ranks() {
  return announced_size() > 1;
}

MpiWorld::MpiWorld() {
  int provided = 0;  // only the main thread calls MPI
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  MPI_Finalize();
}

void MpiWorld::check_same_sweep(const std::string& fingerprint) const {
  std::string mine =
      fingerprint + " ranks " + std::to_string(size_) + "/" + std::to_string(announced_size());
  mine.resize(kFingerprint, '\0');
  std::vector<char> all(kFingerprint * static_cast<std::size_t>(size_));
  MPI_Allgather(mine.data(), static_cast<int>(kFingerprint), MPI_CHAR, all.data(),
                static_cast<int>(kFingerprint), MPI_CHAR, MPI_COMM_WORLD);
  const std::string first(all.data());
  if (size_ != announced_size()) {
    throw sepdyn::InputError(
        "MPI: the world has " + std::to_string(size_) + " ranks but the launcher announced " +
        std::to_string(announced_size()) + "; start every rank with one mpirun or srun");
  }
  for (int r = 1; r < size_; ++r) {
    const std::string other(all.data() + kFingerprint * static_cast<std::size_t>(r));
    if (other != first) {
      throw sepdyn::InputError("MPI: rank " + std::to_string(r) + " runs '" + other +
                               "' but rank 0 runs '" + first +
                               "': every rank must run the same sepdyn on the same sweep");
    }
  }
}

std::string MpiWorld::broadcast(const std::string& text_on_root) const {
  int length = rank_ == 0 ? static_cast<int>(text_on_root.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string text =
      rank_ == 0 ? text_on_root : std::string(static_cast<std::size_t>(length), '\0');
  if (length > 0) MPI_Bcast(text.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  return text;
}

void MpiWorld::share_verdict(const std::string& message_on_root) const {
  const std::string message = broadcast(message_on_root);
  if (!message.empty()) throw sepdyn::InputError(message);
}

std::vector<sepdyn::SweepRow> mpi_sweep(const MpiWorld& world,
                                        const sepdyn::SweepSpec& spec,
                                        const std::vector<std::size_t>& todo,
                                        const std::function<void(std::size_t)>& progress) {
  // a chunk is a few runs per worker of the asking pool, fewer towards the end so that the ranks
  // finish together; rank 0's replies (it polls) then cost little against the runs
  const std::size_t pool = static_cast<std::size_t>(
      spec.threads > 0 ? spec.threads : oneapi::tbb::info::default_concurrency());
  const std::size_t ranks = static_cast<std::size_t>(world.size());
  if (world.rank() != 0) {
    send_text("[]", 0, kRowsTag);  // the first request
    for (;;) {
      const std::vector<unsigned long long> chunk = receive_indices(0);
      if (chunk.empty()) return {};
      const std::vector<std::size_t> runs(chunk.begin(), chunk.end());
      send_text(rows_text(sepdyn::run_sweep_runs(spec, runs)), 0, kRowsTag);
    }
  }
  // rank 0: the runs handed out in order, to whoever asks first
  std::mutex lock;
  std::size_t next = 0, done = 0;
  std::vector<sepdyn::SweepRow> rows;
  const auto take = [&] {
    const std::lock_guard hold(lock);
    const bool stop = spec.interrupt && spec.interrupt->load();
    const std::size_t left = todo.size() - next;
    const std::size_t n =
        stop ? 0
             : std::min(left,
                        std::clamp(left / (4 * ranks * pool), std::size_t{1}, 8 * pool) * pool);
    std::vector<std::size_t> chunk(todo.begin() + static_cast<std::ptrdiff_t>(next),
                                   todo.begin() + static_cast<std::ptrdiff_t>(next + n));
    next += n;
    return chunk;
  };
  const auto keep = [&](std::vector<sepdyn::SweepRow> more) {
    if (more.empty()) return;  // a worker's first request
    const std::lock_guard hold(lock);
    done += more.size();
    for (sepdyn::SweepRow& r : more) rows.push_back(std::move(r));
    if (progress) progress(done);
  };
  // rank 0 works too, on a thread of its own (only this thread calls MPI)
  std::thread local([&] {
    for (std::vector<std::size_t> chunk = take(); !chunk.empty(); chunk = take())
      keep(sepdyn::run_sweep_runs(spec, chunk));
  });
  int working = world.size() - 1;
  while (working > 0) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kRowsTag, MPI_COMM_WORLD, &waiting, &status);
    if (!waiting) {  // a blocking receive would spin a core that rank 0's runs need
      std::this_thread::sleep_for(std::chrono::microseconds(300));
      continue;
    }
    keep(rows_of(receive_text(status)));
    const std::vector<std::size_t> chunk = take();
    const std::vector<unsigned long long> indices(chunk.begin(), chunk.end());
    MPI_Send(indices.data(), static_cast<int>(indices.size()), MPI_UNSIGNED_LONG_LONG,
             status.MPI_SOURCE, kWorkTag, MPI_COMM_WORLD);
    working -= chunk.empty();
  }
  local.join();
  std::sort(rows.begin(), rows.end(),
            [](const sepdyn::SweepRow& a, const sepdyn::SweepRow& b) { return a.run < b.run; });
  return rows;
}

}  // namespace cli
