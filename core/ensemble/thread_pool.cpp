#include "core/ensemble/thread_pool.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace magpend {

int HardwareThreads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

namespace {
std::atomic<int> g_default_threads{0};
}  // namespace

int ThreadsFromEnvironment() {
  const char* v = std::getenv("MAGPEND_THREADS");
  if (v == nullptr || *v == '\0') return 0;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(v, &end, 10);
  if (errno != 0 || *end != '\0' || n < 1 || n > 4096) return -1;
  return static_cast<int>(n);
}

int DefaultThreads() {
  if (const int n = g_default_threads.load(); n > 0) return n;
  if (const int n = ThreadsFromEnvironment(); n > 0) return n;
  return HardwareThreads();
}

void SetDefaultThreads(int threads) { g_default_threads.store(std::max(0, threads)); }

void RunParallel(std::size_t count, int threads, const std::function<void(std::size_t)>& task) {
  const std::size_t wanted = static_cast<std::size_t>(threads > 0 ? threads : DefaultThreads());
  const std::size_t workers = std::max<std::size_t>(1, std::min(wanted, count));
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;  // of the lowest failed index so far
  std::size_t error_index = std::numeric_limits<std::size_t>::max();
  const auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < count;) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
        next.store(count);  // no further task starts
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {  // no more threads: the ones started do the rest
      break;
    }
  }
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace magpend
