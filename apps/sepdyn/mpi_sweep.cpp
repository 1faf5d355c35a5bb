#include "mpi_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>
#include <oneapi/tbb/info.h>

#include "sepdyn/common/error.hpp"

namespace cli {
namespace {

constexpr int kRowsTag = 1;  // worker -> rank 0: the rows of its last chunk (and a request)
constexpr int kWorkTag = 2;  // rank 0 -> worker: the next chunk's run indices (empty: done)
// requests a worker keeps in flight: one chunk to run, the next already on its way, so that a
// worker never waits for rank 0's reply (whose thread shares a core with rank 0's own runs, and
// may wait for the scheduler for a millisecond or more)
constexpr int kRequestsInFlight = 2;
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

// a chunk's run indices as bytes (an empty chunk: done)
std::string indices_bytes(const std::vector<std::size_t>& chunk) {
  const std::vector<unsigned long long> wide(chunk.begin(), chunk.end());
  return std::string(reinterpret_cast<const char*>(wide.data()),
                     wide.size() * sizeof(unsigned long long));
}

std::vector<std::size_t> indices_of(const std::string& bytes) {
  std::vector<unsigned long long> wide(bytes.size() / sizeof(unsigned long long));
  std::memcpy(wide.data(), bytes.data(), wide.size() * sizeof(unsigned long long));
  return {wide.begin(), wide.end()};
}

}  // namespace

bool launched_as_mpi_ranks() {
  return announced_size() > 1;
}

MpiWorld::MpiWorld() : transport_(open_mpi_transport()) {
  rank_ = transport_->rank();
  size_ = transport_->size();
}

MpiWorld::~MpiWorld() = default;  // the transport finalises MPI

void MpiWorld::check_same_sweep(const std::string& fingerprint) const {
  std::string mine =
      fingerprint + " ranks " + std::to_string(size_) + "/" + std::to_string(announced_size());
  mine.resize(kFingerprint - 1);
  const std::vector<std::string> all = transport_->all_gather(mine, static_cast<int>(kFingerprint));
  const std::string& first = all.front();
  if (size_ != announced_size()) {
    throw sepdyn::InputError(
        "MPI: the world has " + std::to_string(size_) + " ranks but the launcher announced " +
        std::to_string(announced_size()) + "; start every rank with one mpirun or srun");
  }
  for (int r = 1; r < size_; ++r) {
    const std::string& other = all[static_cast<std::size_t>(r)];
    if (other != first) {
      throw sepdyn::InputError("MPI: rank " + std::to_string(r) + " runs '" + other +
                               "' but rank 0 runs '" + first +
                               "': every rank must run the same sepdyn on the same sweep");
    }
  }
}

std::string MpiWorld::broadcast(const std::string& text_on_root) const {
  return transport_->broadcast(text_on_root);
}

void MpiWorld::share_verdict(const std::string& message_on_root) const {
  const std::string message = broadcast(message_on_root);
  if (!message.empty()) throw sepdyn::InputError(message);
}

std::vector<sepdyn::SweepRow> mpi_sweep(
    const MpiWorld& world,
    const sepdyn::SweepSpec& spec,
    const std::vector<std::size_t>& todo,
    const std::function<void(std::size_t)>& progress,
    const std::function<void(const sepdyn::SweepRow&)>& arrived) {
  // a chunk is a few runs per worker of the asking pool, fewer towards the end so that the ranks
  // finish together; rank 0's replies (it polls) then cost little against the runs
  const std::size_t pool = static_cast<std::size_t>(
      spec.threads > 0 ? spec.threads : oneapi::tbb::info::default_concurrency());
  const std::size_t ranks = static_cast<std::size_t>(world.size());
  const MpiTransport& mpi = world.transport();
  // what every chunk shares (the text, the seeds' paths, the parsed document), prepared once
  sepdyn::SweepRunner runner(spec);
  if (world.rank() != 0) {
    for (int k = 0; k < kRequestsInFlight; ++k) mpi.send("[]", 0, kRowsTag);  // the first ones
    for (;;) {
      const std::vector<std::size_t> runs = indices_of(mpi.receive(0, kWorkTag));
      if (runs.empty()) {
        // the answers to the other requests in flight are empty too (the runs only run out)
        for (int k = 1; k < kRequestsInFlight; ++k) mpi.receive(0, kWorkTag);
        return {};
      }
      mpi.send(rows_text(runner.run(runs)), 0, kRowsTag);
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
    for (sepdyn::SweepRow& r : more) {
      if (arrived) arrived(r);
      rows.push_back(std::move(r));
    }
    if (progress) progress(done);
  };
  // rank 0 works too, on a thread of its own (only this thread calls MPI)
  std::thread local([&] {
    for (std::vector<std::size_t> chunk = take(); !chunk.empty(); chunk = take())
      keep(runner.run(chunk));
  });
  int working = world.size() - 1;
  std::vector<int> done_sent(static_cast<std::size_t>(world.size()), 0);  // empty chunks, by rank
  while (working > 0) {
    const int from = mpi.probe(kRowsTag);
    if (from < 0) {  // a blocking receive would spin a core that rank 0's runs need
      std::this_thread::sleep_for(std::chrono::microseconds(1000));
      continue;
    }
    keep(rows_of(mpi.receive(from, kRowsTag)));
    const std::vector<std::size_t> chunk = take();
    mpi.send(indices_bytes(chunk), from, kWorkTag);
    if (chunk.empty() && ++done_sent[static_cast<std::size_t>(from)] == kRequestsInFlight)
      --working;
  }
  local.join();
  std::sort(rows.begin(), rows.end(),
            [](const sepdyn::SweepRow& a, const sepdyn::SweepRow& b) { return a.run < b.run; });
  return rows;
}

}  // namespace cli
