#include "chunk_pool.hpp"

#include <new>

namespace taut::pibt8 {

ChunkPool::ChunkPool(std::size_t chunk_bytes) : chunk_((chunk_bytes + 63) / 64 * 64) {
  if (chunk_ == 0 || chunk_ > kSlabBytes) throw std::bad_alloc();
}

void ChunkPool::add_slab() {
  slabs_.emplace_back(kSlabBytes);
  next_ = slabs_.back().at<char>(0);
  end_ = next_ + kSlabBytes;
}

void* ChunkPool::allocate() {
  if (huge_buffers_are_plain()) {
    void* p = ::operator new(chunk_);
    const std::lock_guard<std::mutex> lock(mutex_);
    ++in_use_;
    return p;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  void* p = free_;
  if (p) {
    free_ = *static_cast<void**>(p);
  } else {
    if (std::size_t(end_ - next_) < chunk_) add_slab();
    p = next_;
    next_ += chunk_;
  }
  ++in_use_;
  return p;
}

void ChunkPool::release(void* chunk) {
  if (!chunk) return;
  if (huge_buffers_are_plain()) {
    ::operator delete(chunk);
    const std::lock_guard<std::mutex> lock(mutex_);
    --in_use_;
    return;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  *static_cast<void**>(chunk) = free_;
  free_ = chunk;
  --in_use_;
}

std::size_t ChunkPool::slabs() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return slabs_.size();
}

std::size_t ChunkPool::in_use() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return in_use_;
}

}  // namespace taut::pibt8
