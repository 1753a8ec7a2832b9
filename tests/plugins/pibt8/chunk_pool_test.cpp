// The tile memory of the distance tables: huge-page blocks and the chunk
// pool carved from them, and a cache's tables returning their chunks.
#include "chunk_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <set>

#include "distance_cache.hpp"
#include "distance_table.hpp"
#include "huge_buffer.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/movingai.hpp"

namespace {

using taut::pibt8::ChunkPool;
using taut::pibt8::HugeBuffer;

TEST(Pibt8HugeBuffer, IsZeroFilledAlignedAndMovable) {
  HugeBuffer a(3 * 1000 * 1000 + 7);
  ASSERT_NE(a.data(), nullptr);
  EXPECT_EQ(a.size(), 3u * 1000 * 1000 + 7);
  const auto* bytes = a.at<unsigned char>(0);
  EXPECT_TRUE(std::all_of(bytes, bytes + a.size(), [](unsigned char b) { return b == 0; }));
  if (!taut::pibt8::huge_buffers_are_plain())
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % HugeBuffer::kAlignment, 0u);
  std::memset(a.data(), 0xAB, a.size());  // all of it is writable
  void* where = a.data();
  HugeBuffer b(std::move(a));
  EXPECT_EQ(a.data(), nullptr);
  EXPECT_EQ(b.data(), where);
  EXPECT_EQ(*b.at<unsigned char>(b.size() - 1), 0xAB);
  HugeBuffer c(64);
  c = std::move(b);
  EXPECT_EQ(c.data(), where);
  EXPECT_EQ(HugeBuffer(0).data(), nullptr);
}

TEST(Pibt8ChunkPool, ChunksAreDisjointWritableAndReused) {
  ChunkPool pool(1000);  // rounded up to 1024
  EXPECT_EQ(pool.chunk_bytes(), 1024u);
  // More than two slabs' worth.
  const std::size_t n = 2 * ChunkPool::kSlabBytes / pool.chunk_bytes() + 100;
  std::vector<void*> chunks;
  for (std::size_t i = 0; i < n; ++i) {
    chunks.push_back(pool.allocate());
    std::memset(chunks.back(), int(i & 0xFF), pool.chunk_bytes());
  }
  EXPECT_EQ(pool.in_use(), n);
  std::vector<std::uintptr_t> starts;
  for (void* c : chunks) starts.push_back(reinterpret_cast<std::uintptr_t>(c));
  std::sort(starts.begin(), starts.end());
  for (std::size_t i = 1; i < starts.size(); ++i)
    ASSERT_GE(starts[i] - starts[i - 1], pool.chunk_bytes()) << "chunks overlap";
  for (std::size_t i = 0; i < n; ++i)  // nothing overwrote another chunk
    ASSERT_EQ(*static_cast<unsigned char*>(chunks[i]), (i & 0xFF));
  if (!taut::pibt8::huge_buffers_are_plain()) EXPECT_EQ(pool.slabs(), 3u);
  for (std::size_t i = 0; i < n; i += 2) pool.release(chunks[i]);
  EXPECT_EQ(pool.in_use(), n / 2);
  const std::set<void*> freed(chunks.begin(), chunks.end());
  void* again = pool.allocate();
  if (!taut::pibt8::huge_buffers_are_plain()) {
    EXPECT_TRUE(freed.count(again)) << "a released chunk is reused first";
    EXPECT_EQ(pool.slabs(), 3u);
  }
  pool.release(again);
  for (std::size_t i = 1; i < n; i += 2) pool.release(chunks[i]);
  EXPECT_EQ(pool.in_use(), 0u);
}

TEST(Pibt8ChunkPool, PooledTablesEqualPlainOnesAndGiveTheirChunksBack) {
  const taut::Grid g = taut::read_movingai_map(pibt8_test::map_path("warehouse-20-40-10-2-1.map"));
  taut::pibt8::DistanceTable::Pools pools;
  const taut::pibt8::GridMoves moves(g, 8);
  std::vector<taut::CellId> goals;
  for (taut::CellId c = 0; c < taut::CellId(g.size()) && goals.size() < 6; c += 977)
    if (g.free(c)) goals.push_back(c);
  ASSERT_EQ(goals.size(), 6u);
  {
    std::vector<taut::pibt8::DistanceTable> pooled;
    for (taut::CellId goal : goals) pooled.emplace_back(moves, goal, &pools);
    // Open searches (asked about cells near their goals) hold chunks.
    for (std::size_t i = 0; i < goals.size(); ++i) {
      const taut::pibt8::DistanceTable plain(moves, goals[i]);
      for (taut::CellId c = goals[i] - 3; c <= goals[i] + 3; ++c)
        if (g.free(c)) ASSERT_EQ(pooled[i].at(c), plain.at(c)) << "goal " << goals[i] << " cell " << c;
      ASSERT_FALSE(pooled[i].is_complete());
    }
    EXPECT_GT(pools.narrow.in_use(), 0u);
    pooled[0].complete();  // a finished table is compacted: its chunks go back
    const std::size_t before = pools.narrow.in_use();
    pooled[1].complete();
    EXPECT_LT(pools.narrow.in_use(), before);
    const taut::pibt8::DistanceTable plain(moves, goals[1]);  // complete values as without a pool
    for (taut::CellId c = 0; c < taut::CellId(g.size()); ++c)
      ASSERT_EQ(pooled[1].at(c), plain.at(c)) << "cell " << c;
  }
  EXPECT_EQ(pools.narrow.in_use(), 0u);
  EXPECT_EQ(pools.wide.in_use(), 0u);
}

}  // namespace
