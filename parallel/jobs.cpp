#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>

#include "parallel/jobs_detail.hpp"

namespace asmplan::parallel {

namespace {
std::atomic<double> distributed{0.0};
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

double distributed_seconds() { return distributed.load(); }

void on_root(const std::function<void()>& f) {
  (void)from_root([&] {
    f();
    return std::string();
  });
}

}  // namespace asmplan::parallel

namespace asmplan::parallel::detail {

DistributedClock::DistributedClock() : start_(now()) {}
DistributedClock::~DistributedClock() {
  const double spent = now() - start_;
  double seen = distributed.load();
  while (!distributed.compare_exchange_weak(seen, seen + spent)) {
  }
}

std::vector<std::size_t> pending_in_handout_order(const Jobs& jobs, const Records& records) {
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < jobs.count; ++i)
    if (i >= records.known.size() || !records.known[i]) pending.push_back(i);
  if (!jobs.cost.empty()) {
    if (jobs.cost.size() != jobs.count) throw std::logic_error("parallel::Jobs: one cost per job expected");
    std::stable_sort(pending.begin(), pending.end(), [&](std::size_t a, std::size_t b) { return jobs.cost[a] > jobs.cost[b]; });
  }
  return pending;
}

void run_on_threads(const Jobs& jobs, const std::vector<std::size_t>& indices,
                    const std::function<void(std::size_t, std::string)>& sink) {
  std::mutex serial;
  tbb::task_arena arena(jobs.threads == 0 ? tbb::task_arena::automatic : static_cast<int>(jobs.threads));
  arena.execute([&] {
    // Grain 1 in hand-out order: a thread takes the next job when it is free.
    tbb::parallel_for(std::size_t{0}, indices.size(), [&](std::size_t k) {
      std::string result = jobs.run(indices[k]);
      const std::lock_guard lock(serial);
      sink(indices[k], std::move(result));
    });
  });
}

std::vector<std::optional<std::string>> start_results(const Jobs& jobs, const Records& records) {
  std::vector<std::optional<std::string>> results(jobs.count);
  for (std::size_t i = 0; i < std::min(jobs.count, records.known.size()); ++i) results[i] = records.known[i];
  return results;
}

std::vector<std::string> finish_results(std::vector<std::optional<std::string>> results) {
  std::vector<std::string> out;
  out.reserve(results.size());
  for (auto& r : results) {
    if (!r) throw std::logic_error("parallel::distribute: a job was never run");
    out.push_back(std::move(*r));
  }
  return out;
}

std::vector<std::string> distribute_here(const Jobs& jobs, const Records& records) {
  const DistributedClock clock;
  std::vector<std::optional<std::string>> results = start_results(jobs, records);
  run_on_threads(jobs, pending_in_handout_order(jobs, records), [&](std::size_t i, std::string result) {
    if (records.on_result) records.on_result(i, result);
    results[i] = std::move(result);
  });
  return finish_results(std::move(results));
}

}  // namespace asmplan::parallel::detail
