#include "core/ensemble/tiles.hpp"

#include "core/model/random.hpp"

#include <algorithm>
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

void RunTiles(std::size_t count, int threads, const std::function<void(std::size_t)>& run) {
  RunParallel(count, threads, run);
}

}  // namespace magpend
