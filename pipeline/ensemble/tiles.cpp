#include "ensemble/tiles.hpp"

#include "model/random.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace magpend {

std::vector<std::size_t> ChooseIndices(std::size_t n, std::size_t count, std::uint64_t* state) {
  SplitMix64 rng(*state);
  const auto next = [&rng] { return rng.Next(); };
  count = std::min(count, n);
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  // A partial Fisher–Yates shuffle.
  for (std::size_t i = 0; i < count; ++i) std::swap(all[i], all[i + next() % (n - i)]);
  all.resize(count);
  std::sort(all.begin(), all.end());
  *state = rng.state();
  return all;
}

int HardwareThreads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

void RunTiles(std::size_t count, int threads, const std::function<void(std::size_t)>& run) {
  const int workers =
      std::max(1, std::min(threads > 0 ? threads : HardwareThreads(), static_cast<int>(count)));
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (std::size_t t; (t = next.fetch_add(1)) < count;) {
      try {
        run(t);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(count);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace magpend
