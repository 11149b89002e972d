// The tile results' byte codec and RunDistributedTiles in one process (the MPI runs are
// tests/mpi/*.sh, under mpirun).
#include "core/ensemble/distributed.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <stdexcept>
#include <vector>

namespace magpend {
namespace {

struct Cell {
  int code;
  double amplitude;
  std::array<double, 2> last;
};

TEST(TileBuffer, ValuesAndVectorsComeBackInOrder) {
  TileBuffer b;
  b.Put(7);
  b.PutVector(std::vector<double>{1.5, -2.25, 1e-300});
  b.PutVector(std::vector<Cell>{{3, 0.5, {1, 2}}, {11, -0.25, {3, 4}}});
  b.PutVector(std::vector<float>{});
  b.Put(2.5f);
  TileBuffer r(b.bytes());  // as it arrives from another rank
  EXPECT_EQ(r.Get<int>(), 7);
  EXPECT_EQ(r.GetVector<double>(), (std::vector<double>{1.5, -2.25, 1e-300}));
  const auto cells = r.GetVector<Cell>();
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[1].code, 11);
  EXPECT_EQ(cells[1].last[1], 4.0);
  EXPECT_TRUE(r.GetVector<float>().empty());
  EXPECT_EQ(r.Get<float>(), 2.5f);
  EXPECT_THROW(r.Get<int>(), std::logic_error);  // nothing left
}

TEST(TileBuffer, ATruncatedMessageIsAnErrorNotARead) {
  TileBuffer b;
  b.PutVector(std::vector<double>(10, 1.0));
  TileBuffer r(b.bytes().substr(0, b.bytes().size() - 1));
  EXPECT_THROW(r.GetVector<double>(), std::logic_error);
}

TEST(DistributedTiles, OneProcessStoresEveryTileOnce) {
  EXPECT_EQ(cluster::Size(), 1);  // not under mpirun
  for (int threads : {1, 3}) {
    std::vector<double> out(50, -1.0);
    std::vector<std::atomic<int>> stored(50);
    RunDistributedTiles(
        out.size(), threads,
        [](std::size_t t, TileBuffer* b) { b->Put(0.5 * static_cast<double>(t)); },
        [&](std::size_t t, TileBuffer* b) {
          out[t] = b->Get<double>();
          ++stored[t];
        });
    for (std::size_t t = 0; t < out.size(); ++t) {
      EXPECT_EQ(out[t], 0.5 * static_cast<double>(t));
      EXPECT_EQ(stored[t].load(), 1);
    }
  }
  EXPECT_TRUE(cluster::TakeTileCounts().empty());
}

TEST(DistributedTiles, TheFirstFailureInTileOrderIsRethrown) {
  try {
    RunDistributedTiles(
        20, 1,
        [](std::size_t t, TileBuffer*) {
          if (t == 5) throw std::invalid_argument("tile 5");
          if (t == 9) throw std::runtime_error("tile 9");
        },
        [](std::size_t, TileBuffer*) {});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "tile 5");
  }
}

}  // namespace
}  // namespace magpend
