// The ikd-Tree node pool: free slots are reused, runs stay inside one chunk, chunks go back to
// the allocator as soon as nothing in them is live, victims are the emptiest chunks.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "map/ikd_node_pool.hpp"

namespace sextant::map {
namespace {

constexpr std::uint32_t kChunk = IkdNodePool::kChunkSize;

TEST(IkdNodePool, FreedSlotsAreReusedBeforeTheBumpChunkGrows) {
  IkdNodePool pool;
  std::vector<std::uint32_t> got;
  for (std::uint32_t i = 0; i < 3 * kChunk; ++i) got.push_back(pool.Alloc());
  EXPECT_EQ(pool.HeldChunks(), 3U);
  for (std::uint32_t i = 0; i < 3 * kChunk; i += 2) pool.Free(got[i]);  // half of every chunk
  EXPECT_EQ(pool.LiveCount(), 3U * kChunk / 2);
  EXPECT_EQ(pool.FreeCount(), 3U * kChunk / 2);
  for (std::uint32_t i = 0; i < 3 * kChunk / 2; ++i) {
    const std::uint32_t n = pool.Alloc();
    EXPECT_EQ(n % 2, 0U) << "a freed slot, not a new one";
  }
  EXPECT_EQ(pool.HeldChunks(), 3U);
  EXPECT_EQ(pool.FreeCount(), 0U);
}

TEST(IkdNodePool, RunsNeverStraddleChunks) {
  IkdNodePool pool;
  std::uint32_t total = 0;
  for (std::uint32_t len = 1; total < 5 * kChunk; len = len % 63 + 1) {
    const std::uint32_t first = pool.AllocRun(len);
    EXPECT_TRUE(IkdNodePool::OneChunk(first, len)) << first << " + " << len;
    total += len;
  }
  EXPECT_EQ(pool.LiveCount(), total);
  // The tails skipped at chunk ends are free slots, counted as such.
  EXPECT_EQ(pool.LiveCount() + pool.FreeCount(), pool.HeldChunks() * kChunk);
}

TEST(IkdNodePool, AChunkIsReleasedWithItsLastNodeAndItsSlotReusedFirst) {
  IkdNodePool pool;
  std::vector<std::uint32_t> first_chunk;
  for (std::uint32_t i = 0; i < kChunk; ++i) first_chunk.push_back(pool.AllocRun(1));
  const std::uint32_t second = pool.AllocRun(1);  // opens chunk 1 (the bump chunk now)
  EXPECT_EQ(IkdNodePool::ChunkOf(second), 1U);
  const std::size_t bytes_two = pool.Bytes();
  for (const std::uint32_t n : first_chunk) pool.Free(n);
  EXPECT_EQ(pool.HeldChunks(), 1U) << "chunk 0 went back when its last node was freed";
  EXPECT_LT(pool.Bytes(), bytes_two);
  for (std::uint32_t i = 1; i < kChunk; ++i) pool.AllocRun(1);  // fills chunk 1
  const std::uint32_t next = pool.AllocRun(4);
  EXPECT_EQ(IkdNodePool::ChunkOf(next), 0U) << "the lowest released slot is reopened";
  pool.Free(second);
  EXPECT_EQ(pool.HeldChunks(), 2U);
}

TEST(IkdNodePool, VictimsAreTheEmptiestChunksAndTheirSlotsAreNotHandedOut) {
  IkdNodePool pool;
  std::vector<std::uint32_t> nodes;
  for (std::uint32_t i = 0; i < 4 * kChunk; ++i) nodes.push_back(pool.AllocRun(1));
  // Chunk 1 keeps 100 live nodes, chunk 2 keeps 500, chunks 0 and 3 stay full.
  for (std::uint32_t i = kChunk + 100; i < 2 * kChunk; ++i) pool.Free(nodes[i]);
  for (std::uint32_t i = 2 * kChunk + 500; i < 3 * kChunk; ++i) pool.Free(nodes[i]);
  ASSERT_EQ(pool.MarkVictims(0, kChunk), 2U) << "both partly used chunks, emptiest first";
  EXPECT_TRUE(pool.IsVictim(nodes[kChunk]));
  EXPECT_TRUE(pool.IsVictim(nodes[2 * kChunk]));
  EXPECT_FALSE(pool.IsVictim(nodes[0]));
  const std::uint32_t n = pool.Alloc();
  EXPECT_FALSE(pool.IsVictim(n)) << "no slot of a chunk being evacuated";
  for (std::uint32_t i = kChunk; i < kChunk + 100; ++i) pool.Free(nodes[i]);
  for (std::uint32_t i = 2 * kChunk; i < 2 * kChunk + 500; ++i) pool.Free(nodes[i]);
  EXPECT_TRUE(pool.EndEvacuation()) << "emptied victims were released";
  EXPECT_EQ(pool.HeldChunks(), 3U);  // chunks 0, 3 and the bump chunk n came from
  IkdNodePool other;
  for (std::uint32_t i = 0; i < 2 * kChunk; ++i) other.AllocRun(1);
  other.Free(5);
  EXPECT_EQ(other.MarkVictims(0, 1000), 0U) << "a victim's 1023 live nodes exceed the budget";
}

}  // namespace
}  // namespace sextant::map
