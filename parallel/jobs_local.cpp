// parallel/jobs.hpp in a build without MPI: one process, the jobs on its threads.
#include "parallel/jobs_detail.hpp"

namespace asmplan::parallel {

Session::Session(int&, char**&) {}
Session::~Session() = default;

int rank() { return 0; }
int ranks() { return 1; }

std::vector<std::string> distribute(const Jobs& jobs, const Records& records) { return detail::distribute_here(jobs, records); }

std::string from_root(const std::function<std::string()>& read) { return read(); }

}  // namespace asmplan::parallel
