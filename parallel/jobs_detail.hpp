#pragma once
/// What the MPI and the one-process implementations of parallel/jobs.hpp share.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "parallel/jobs.hpp"

namespace asmplan::parallel::detail {

/// The jobs still to run (not in records.known), most expensive first, ties by index.
std::vector<std::size_t> pending_in_handout_order(const Jobs& jobs, const Records& records);

/// Runs `indices` on this process's threads (jobs.threads); `sink(i, result)` is called serialised.
void run_on_threads(const Jobs& jobs, const std::vector<std::size_t>& indices,
                    const std::function<void(std::size_t, std::string)>& sink);

/// Adds its lifetime to distributed_seconds(): one at the start of each distribute().
class DistributedClock {
 public:
  DistributedClock();
  ~DistributedClock();
  DistributedClock(const DistributedClock&) = delete;
  DistributedClock& operator=(const DistributedClock&) = delete;

 private:
  double start_;
};

/// distribute() on this process alone (one rank, or a build without MPI).
std::vector<std::string> distribute_here(const Jobs& jobs, const Records& records);

/// The known results, with room for the new ones: `count` entries.
std::vector<std::optional<std::string>> start_results(const Jobs& jobs, const Records& records);

/// Every entry filled (a job that never ran is a logic error), in index order.
std::vector<std::string> finish_results(std::vector<std::optional<std::string>> results);

}  // namespace asmplan::parallel::detail
