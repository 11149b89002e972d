// tiles.hpp: a sweep's cells cut into tiles and run on worker threads.
//
// A tile is a unit of work whose result depends only on its own cells (the kernel's lanes are
// independent), so the order in which tiles are taken, the thread that takes them, and whether
// they run in one process or are spread over several, never change a result: a later step can
// hand tiles to processes or machines and merge identical maps.
//
//   RunTiles(tiles.size(), 0, [&](std::size_t t) { Compute(tiles[t]); });
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/ensemble/thread_pool.hpp"

namespace magpend {

// Calls run(t) once for every t in [0, count) on `threads` workers (0: hardware concurrency) of
// the thread pool (RunParallel), tiles taken in index order from a shared counter. After all
// workers stop, the first exception in tile order is rethrown.
void RunTiles(std::size_t count, int threads, const std::function<void(std::size_t)>& run);

// `count` distinct indices of [0, n) in increasing order, drawn with SplitMix64 from *state (which
// advances): the same sample on every platform and standard library, for the sweeps' checks.
std::vector<std::size_t> ChooseIndices(std::size_t n, std::size_t count, std::uint64_t* state);

}  // namespace magpend
