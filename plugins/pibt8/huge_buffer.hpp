#pragma once
// A zero-filled block of memory in its own mapping, 2 MB aligned and marked
// for transparent huge pages (madvise), for the per-cell arrays of a query
// and the slabs of chunk_pool.hpp.
//
// On virtual machines each first touch of a 4 KB page is a page fault of
// several microseconds; a 256 x 256 map's per-cell arrays are a few hundred
// such pages, filled at every query. One huge page is one fault. Where huge
// pages are off the block is ordinary pages and nothing is lost. Sanitized
// builds use operator new, so the sanitizers see the block.
#include <cstddef>

namespace taut::pibt8 {

// True iff blocks come from operator new (sanitized builds).
bool huge_buffers_are_plain();

class HugeBuffer {
 public:
  static constexpr std::size_t kAlignment = std::size_t(2) << 20;

  HugeBuffer() = default;
  // At least `bytes` bytes, all zero; throws std::bad_alloc.
  explicit HugeBuffer(std::size_t bytes);
  HugeBuffer(HugeBuffer&& other) noexcept;
  HugeBuffer& operator=(HugeBuffer&& other) noexcept;
  HugeBuffer(const HugeBuffer&) = delete;
  HugeBuffer& operator=(const HugeBuffer&) = delete;
  ~HugeBuffer();

  void* data() const { return data_; }
  std::size_t size() const { return size_; }  // as asked for
  template <class T>
  T* at(std::size_t offset_bytes) const {
    return reinterpret_cast<T*>(static_cast<char*>(data_) + offset_bytes);
  }

 private:
  void release();
  void* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t mapped_ = 0;  // 0: from operator new
};

}  // namespace taut::pibt8
