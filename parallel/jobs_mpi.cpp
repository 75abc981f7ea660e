// parallel/jobs.hpp over MPI (ASMPLAN_MPI=ON, issue 13): the root's main thread hands out job
// indices from one queue ordered by expected cost and collects results, a thread of the root runs
// jobs from the same queue on the root's TBB threads, and every other rank asks for as many jobs
// as it has threads, runs them, and sends their results back with its next request. At the end
// the root broadcasts every result, so every rank merges the same bytes in the same order.
// Only the root's main thread calls MPI (MPI_THREAD_FUNNELED).
#include <mpi.h>

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "geometry/errors.hpp"
#include "parallel/bytes.hpp"
#include "parallel/jobs_detail.hpp"

namespace asmplan::parallel {

namespace {

constexpr int kRoot = 0;
constexpr int kTagResults = 1;  ///< worker -> root: its thread count, then finished (index, result)s
constexpr int kTagWork = 2;     ///< root -> worker: job indices, none = stop
/// The root's main thread polls for requests (MPI_Iprobe) and sleeps between polls instead of
/// blocking in MPI_Recv, which OpenMPI busy-waits: the core stays with the root's own job thread.
constexpr auto kPollPause = std::chrono::microseconds(200);
/// MPI counts are int: large buffers go in pieces.
constexpr std::size_t kMaxMessage = std::size_t{1} << 30;

bool mpi_running() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised != 0 && finalised == 0;
}

[[noreturn]] void abort_run(const char* what) {
  std::fprintf(stderr, "asmplan: error: a job failed on rank %d: %s\n", rank(), what);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::terminate();
}

void send_bytes(const std::string& bytes, int to, int tag) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) abort_run("a message over 2 GB");
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::string receive_bytes(const MPI_Status& probed) {
  int size = 0;
  MPI_Get_count(&probed, MPI_BYTE, &size);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  MPI_Recv(bytes.data(), size, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

/// Broadcasts the root's `bytes` to every rank, in pieces below MPI's int count.
void broadcast_bytes(std::string& bytes) {
  std::uint64_t size = bytes.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, kRoot, MPI_COMM_WORLD);
  bytes.resize(size);
  for (std::size_t at = 0; at < size; at += kMaxMessage)
    MPI_Bcast(bytes.data() + at, static_cast<int>(std::min(kMaxMessage, size - at)), MPI_BYTE, kRoot, MPI_COMM_WORLD);
}

std::size_t thread_count(const Jobs& jobs) {
  return jobs.threads != 0 ? jobs.threads : static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
}

/// The root's side: the queue, the results, and the hook, shared by its two threads.
class Coordinator {
 public:
  Coordinator(const Jobs& jobs, const Records& records)
      : jobs_(jobs), records_(records), queue_(detail::pending_in_handout_order(jobs, records)),
        results_(detail::start_results(jobs, records)) {}

  std::vector<std::optional<std::string>> run() {
    std::exception_ptr local_failure;
    std::thread local([&] {
      try {
        run_local();
      } catch (...) {
        local_failure = std::current_exception();
      }
    });
    serve_workers();
    local.join();
    if (local_failure) std::rethrow_exception(local_failure);
    return std::move(results_);
  }

 private:
  /// The root's own share: each of its threads takes the next queued job when it is free.
  void run_local() {
    tbb::task_arena arena(jobs_.threads == 0 ? tbb::task_arena::automatic : static_cast<int>(jobs_.threads));
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, queue_.size(), [&](std::size_t) {
        const std::vector<std::size_t> job = take(1);
        if (job.empty()) return;
        store(job.front(), jobs_.run(job.front()));
      });
    });
  }

  void serve_workers() {
    int active = ranks() - 1;
    while (active > 0) {
      int waiting = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagResults, MPI_COMM_WORLD, &waiting, &status);
      if (waiting == 0) {
        std::this_thread::sleep_for(kPollPause);
        continue;
      }
      const std::string message = receive_bytes(status);
      ByteReader in(message);
      const std::uint64_t threads = in.u64();
      for (std::uint64_t n = in.u64(); n > 0; --n) {
        const std::uint64_t i = in.u64();
        store(i, in.text());
      }
      const std::vector<std::size_t> next = take(std::max<std::uint64_t>(1, threads));
      ByteWriter out;
      out.ints(next);
      send_bytes(std::move(out).bytes(), status.MPI_SOURCE, kTagWork);
      if (next.empty()) --active;
    }
  }

  std::vector<std::size_t> take(std::size_t n) {
    const std::lock_guard lock(mutex_);
    std::vector<std::size_t> out;
    for (; n > 0 && next_ < queue_.size(); --n) out.push_back(queue_[next_++]);
    return out;
  }

  void store(std::size_t i, std::string result) {
    const std::lock_guard lock(mutex_);
    if (i >= results_.size() || results_[i]) abort_run("a result for a job that was not handed out");
    if (records_.on_result) records_.on_result(i, result);
    results_[i] = std::move(result);
  }

  const Jobs& jobs_;
  const Records& records_;
  std::vector<std::size_t> queue_;
  std::size_t next_ = 0;
  std::vector<std::optional<std::string>> results_;
  std::mutex mutex_;
};

/// A worker rank's side: request, run, send the results with the next request, until told to stop.
void work(const Jobs& jobs) {
  const std::size_t threads = thread_count(jobs);
  std::vector<std::pair<std::size_t, std::string>> finished;
  for (;;) {
    ByteWriter request;
    request.u64(threads);
    request.u64(finished.size());
    for (const auto& [i, result] : finished) {
      request.u64(i);
      request.text(result);
    }
    send_bytes(std::move(request).bytes(), kRoot, kTagResults);
    finished.clear();
    MPI_Status status;
    MPI_Probe(kRoot, kTagWork, MPI_COMM_WORLD, &status);
    const std::string message = receive_bytes(status);
    ByteReader in(message);
    const std::vector<std::size_t> indices = in.ints<std::size_t>();
    if (indices.empty()) return;
    try {
      detail::run_on_threads(jobs, indices, [&](std::size_t i, std::string result) { finished.emplace_back(i, std::move(result)); });
    } catch (const std::exception& e) {
      abort_run(e.what());
    }
  }
}

/// Whether mpirun, srun or another MPI launcher started this process (OpenMPI's, PMI's and PMIx's
/// variables): a plain run stays a plain process, without MPI's start-up.
bool launched_by_mpi() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(variable) != nullptr) return true;
  return false;
}

}  // namespace

Session::Session(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    std::fprintf(stderr, "asmplan: error: the MPI library does not support MPI_THREAD_FUNNELED\n");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
}

Session::~Session() {
  if (mpi_running()) MPI_Finalize();
}

int rank() {
  if (!mpi_running()) return 0;
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int ranks() {
  if (!mpi_running()) return 1;
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

std::vector<std::string> distribute(const Jobs& jobs, const Records& records) {
  if (ranks() == 1) return detail::distribute_here(jobs, records);
  // All ranks start together: a rank still in its serial part would otherwise leave the root
  // working alone, and distributed_seconds() would count that wait as distributed time.
  MPI_Barrier(MPI_COMM_WORLD);
  const detail::DistributedClock clock;
  std::string all;
  if (is_root()) {
    ByteWriter out;
    try {
      for (std::string& result : detail::finish_results(Coordinator(jobs, records).run())) out.text(result);
    } catch (const std::exception& e) {
      abort_run(e.what());  // the other ranks wait for the broadcast: end them all
    }
    all = std::move(out).bytes();
  } else {
    work(jobs);
  }
  broadcast_bytes(all);
  std::vector<std::string> results;
  results.reserve(jobs.count);
  ByteReader in(all);
  for (std::size_t i = 0; i < jobs.count; ++i) results.push_back(in.text());
  return results;
}

std::string from_root(const std::function<std::string()>& read) {
  if (ranks() == 1) return read();
  enum : std::uint64_t { ok = 0, input_error = 1, other_error = 2 };
  std::string status;
  if (is_root()) {
    ByteWriter out;
    try {
      std::string bytes = read();
      out.u64(ok);
      out.text(bytes);
    } catch (const InputError& e) {
      out.u64(input_error);
      out.text(e.what());
    } catch (const std::exception& e) {
      out.u64(other_error);
      out.text(e.what());
    }
    status = std::move(out).bytes();
  }
  broadcast_bytes(status);
  ByteReader in(status);
  const std::uint64_t kind = in.u64();
  std::string payload = in.text();
  if (kind == input_error) throw InputError(payload);
  if (kind == other_error) throw std::runtime_error(payload);
  return payload;
}

}  // namespace asmplan::parallel
