// Batch calls on every core: a deterministic parallel loop.
//
//   resolve_jobs(jobs)            jobs, or the hardware threads when 0
//   parallel_for(n, jobs, task)   task(i) for i in [0, n) on up to `jobs` threads
//
// parallel_for hands the indices out in increasing order, one at a time, to
// the calling thread and up to jobs - 1 threads it starts (each index once;
// clipkit's per-thread workspaces are per thread, so tasks that call clipkit
// do not share scratch memory). When a task throws, no task with a larger
// index is started, the tasks already running finish, and the exception of
// the smallest failing index is rethrown in the calling thread. So the
// outcome (every result below the first failing index, and that index's
// error) is the same as the plain loop `for (i = 0; i < n; ++i) task(i)` that
// stops at its first exception, whatever the number of threads; tasks must
// write only their own outputs (results[i]). If the system cannot start a
// thread, the threads already running (at least the caller) do all the work.
// Nothing is kept after the call: the threads are joined before it returns.
#pragma once

#include <cstddef>
#include <functional>

namespace clipkit {

// At most this many threads per call.
inline constexpr unsigned kMaxJobs = 256;

// jobs if it is in 1..kMaxJobs, the hardware threads (at least 1, at most
// kMaxJobs) for 0, kMaxJobs above it.
unsigned resolve_jobs(unsigned jobs);

void parallel_for(std::size_t n, unsigned jobs, const std::function<void(std::size_t)>& task);

}  // namespace clipkit
