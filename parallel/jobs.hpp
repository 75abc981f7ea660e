#pragma once
/// Independent jobs over the processes of an MPI run and the threads of each (issue 13). One
/// interface for both builds: with ASMPLAN_MPI=ON and several ranks (mpirun, srun) the root hands
/// out job indices from a queue ordered by expected cost, every rank runs its share on its TBB
/// threads, and every rank ends with every result in index order; otherwise (one rank, or a build
/// without MPI) the jobs run on this process's threads. A job's result is its bytes (the caller
/// encodes it, parallel/bytes.hpp), so what a caller merges is the same whoever ran each job, and a
/// fixed merge order makes the output independent of rank and thread counts.
///
/// MPI stays in parallel/jobs_mpi.cpp; this header and its callers never see it.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace asmplan::parallel {

/// The process group of one tool run. Construct one at the start of main() (it calls MPI_Init
/// when built with MPI) and keep it to the end (MPI_Finalize). Without a Session, and in builds
/// without MPI, the run is one process of rank 0.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

int rank();   ///< this process's rank, 0 without MPI
int ranks();  ///< processes in the run, 1 without MPI
inline bool is_root() { return rank() == 0; }

/// Results already known (a checkpoint, parallel/checkpoint.hpp) and a hook for new ones.
struct Records {
  /// Per job, its result when already known (only read on the root); empty: all unknown.
  std::vector<std::optional<std::string>> known;
  /// Called on the root, serialised, with each new result as it arrives (in any order).
  std::function<void(std::size_t job, const std::string& result)> on_result;
};

struct Jobs {
  std::size_t count = 0;
  /// Expected cost of each job (any unit): jobs are handed out most expensive first (ties: lower
  /// index first), so the long ones do not end the run alone. Empty: index order.
  std::vector<double> cost;
  /// Runs job i on any rank, on any thread: must be thread-safe and depend only on i and on
  /// inputs every rank holds.
  std::function<std::string(std::size_t)> run;
  std::size_t threads = 0;  ///< threads per rank, 0: oneTBB's default
};

/**
 * Runs every job not in `records.known` exactly once over all ranks and threads.
 * @return on every rank, every job's result (known or new) in index order.
 * @pre every rank calls it with the same count, cost and threads (collective).
 */
std::vector<std::string> distribute(const Jobs& jobs, const Records& records = {});

/// Wall-clock seconds this process spent in distribute() so far: the distributable part of a run,
/// against which the serial rest (reading, merging, writing) is measured (docs/performance.md).
double distributed_seconds();

/// Runs `read` on the root only and returns its bytes on every rank: how the root alone reads a
/// run's inputs (apps/inputs.hpp; no file system shared by the ranks is needed). An InputError it
/// throws is thrown on every rank with the same message, any other failure as a
/// std::runtime_error, so all ranks leave together. Collective.
std::string from_root(const std::function<std::string()>& read);

/// from_root for work without a result (reading a checkpoint, a file only the root may touch).
void on_root(const std::function<void()>& f);

}  // namespace asmplan::parallel
