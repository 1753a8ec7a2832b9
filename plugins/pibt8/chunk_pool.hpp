#pragma once
// Fixed-size memory chunks for the distance tables' tiles, carved from 2 MB
// slabs that ask the kernel for transparent huge pages (huge_buffer.hpp).
//
// Why: a table's tiles are many small blocks first written during its
// search, and on virtual machines each first touch of a 4 KB page costs
// microseconds (a page fault), a large share of a small query's time. A slab backed by one huge page costs one
// fault. Where huge pages are off, the slabs are ordinary pages and nothing
// is lost. Freed chunks are kept for reuse (a long run's tables come and
// go); the slabs go back to the system with the pool. Thread-safe.
// Sanitized builds take every chunk from operator new, so the sanitizers
// see each one.
#include <cstddef>
#include <mutex>
#include <vector>

#include "huge_buffer.hpp"

namespace taut::pibt8 {

class ChunkPool {
 public:
  static constexpr std::size_t kSlabBytes = HugeBuffer::kAlignment;

  // Chunks of `chunk_bytes` (rounded up to 64), at most a slab.
  explicit ChunkPool(std::size_t chunk_bytes);
  ChunkPool(const ChunkPool&) = delete;
  ChunkPool& operator=(const ChunkPool&) = delete;

  // Uninitialised memory for one chunk; throws std::bad_alloc.
  void* allocate();
  void release(void* chunk);

  std::size_t chunk_bytes() const { return chunk_; }
  // Slabs held (each kSlabBytes), and chunks handed out and not released.
  std::size_t slabs() const;
  std::size_t in_use() const;

 private:
  void add_slab();

  mutable std::mutex mutex_;
  std::size_t chunk_;
  std::vector<HugeBuffer> slabs_;
  void* free_ = nullptr;  // released chunks, each holding the next one's address
  char* next_ = nullptr;  // the last slab's unused part
  char* end_ = nullptr;
  std::size_t in_use_ = 0;
};

}  // namespace taut::pibt8
