#pragma once
// A sweep over the ranks of an MPI world (`mpirun -np N sepdyn sweep ...`, `srun sepdyn sweep`):
// rank 0 hands the runs out in chunks as ranks ask for them (dynamic balance: runs differ in
// length), runs chunks itself on a thread of its own, gathers every row and alone writes
// sweep.csv, the same rows in the same order as a threaded sweep. Every rank runs its chunks on
// its own worker pool (--threads). Built only when OpenMPI is found (SEPDYN_WITH_MPI); the MPI
// calls themselves are in a plugin that only such a sweep loads (mpi_transport.hpp).

#include <cstddef>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "mpi_transport.hpp"

#include "sepdyn/study/sweep.hpp"

namespace cli {

/// True when a launcher (mpirun, srun) started this process as one of several ranks: its
/// environment says so. A plain process never starts MPI.
bool launched_as_mpi_ranks();

/// MPI for the life of a sweep: initialised on construction, finalised on destruction (also
/// when an error unwinds), so that every rank exits cleanly.
class MpiWorld {
 public:
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Throws InputError on every rank unless all run the same sepdyn on the same sweep and the
  /// world has the size the launcher announced.
  void check_same_sweep(const std::string& fingerprint) const;
  /// Rank 0's verdict on its set-up (the output folder, --resume), given to every rank: an
  /// empty message goes on; any other is thrown as InputError on every rank.
  void share_verdict(const std::string& message_on_root) const;
  /// Rank 0's text, on every rank.
  std::string broadcast(const std::string& text_on_root) const;
  /// The MPI calls (the plugin's); null in a build without MPI.
  const MpiTransport& transport() const { return *transport_; }

 private:
  std::unique_ptr<MpiTransport> transport_;
  int rank_ = 0, size_ = 1;
};

/// The sweep's `todo` runs over the world. On rank 0: every row finished, in run order; on the
/// others: empty. On rank 0, as rows arrive, `arrived(row)` is called with each (one at a time)
/// and then `progress(done)`.
std::vector<sepdyn::SweepRow> mpi_sweep(
    const MpiWorld& world,
    const sepdyn::SweepSpec& spec,
    const std::vector<std::size_t>& todo,
    const std::function<void(std::size_t)>& progress,
    const std::function<void(const sepdyn::SweepRow&)>& arrived);

#ifndef SEPDYN_WITH_MPI
// built without MPI: never launched as ranks, and no world is ever made
inline bool launched_as_mpi_ranks() {
  return false;
}
inline MpiWorld::MpiWorld() = default;
inline MpiWorld::~MpiWorld() = default;
inline void MpiWorld::check_same_sweep(const std::string&) const {}
inline void MpiWorld::share_verdict(const std::string&) const {}
inline std::string MpiWorld::broadcast(const std::string& text) const {
  return text;
}
#endif

}  // namespace cli
