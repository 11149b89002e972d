// thread_pool.hpp: the one pool of worker threads of the library, for the sweeps' tiles
// (RunTiles) and the bifurcation diagrams' values.
//
// A call runs `count` tasks, task(i) once for every i in [0, count), on up to `threads` workers,
// the calling thread among them. Workers take the next index from a shared counter, so tasks start
// in index order; a task must depend only on its own index (and write only its own results), then
// which worker runs it, and how many there are, never changes a result.
//
// An exception thrown by a task is captured, not lost on its thread: no further task starts, the
// tasks already running finish, every worker is joined, and then the first exception in task
// order (the lowest index that threw: the one a sequential loop would have thrown) is rethrown in
// the caller.
//
//   std::vector<double> out(n);
//   RunParallel(n, 0, [&](std::size_t i) { out[i] = Compute(i); });   // 0: DefaultThreads()
#pragma once

#include <cstddef>
#include <functional>

namespace magpend {

// Calls task(i) for every i in [0, count) on min(threads, count) workers (threads 0:
// DefaultThreads()), the caller being one of them; rethrows the first exception in task order after
// all workers stopped. Where the system refuses another thread, the workers already started do the
// rest.
void RunParallel(std::size_t count, int threads, const std::function<void(std::size_t)>& task);

// Hardware threads, at least 1.
int HardwareThreads();

// The worker count of a computation that names none (threads 0): the process's setting
// (SetDefaultThreads, from `magpend run --threads N`) when > 0, else the environment's
// MAGPEND_THREADS when it is a positive integer, else HardwareThreads(). `make report` sets
// MAGPEND_THREADS so that parallel jobs share the cores instead of each taking all of them.
int DefaultThreads();
void SetDefaultThreads(int threads);  // 0: back to MAGPEND_THREADS / hardware
// MAGPEND_THREADS parsed: its value (> 0), 0 when unset, -1 when set but not a positive integer.
int ThreadsFromEnvironment();

}  // namespace magpend
