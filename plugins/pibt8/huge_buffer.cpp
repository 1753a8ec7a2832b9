#include "huge_buffer.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <cstring>
#include <new>
#include <utility>

namespace taut::pibt8 {

bool huge_buffers_are_plain() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

HugeBuffer::HugeBuffer(std::size_t bytes) : size_(bytes) {
  if (bytes == 0) return;
  if (huge_buffers_are_plain()) {
    data_ = ::operator new(bytes);
    std::memset(data_, 0, bytes);
    return;
  }
  const std::size_t length = (bytes + kAlignment - 1) & ~(kAlignment - 1);
  // Map one alignment more and keep the aligned part: a huge page needs a
  // 2 MB-aligned address.
  void* raw = mmap(nullptr, length + kAlignment, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto begin = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (begin + kAlignment - 1) & ~(std::uintptr_t(kAlignment) - 1);
  if (aligned > begin) munmap(raw, aligned - begin);
  const std::uintptr_t end = begin + length + kAlignment;
  if (end > aligned + length) munmap(reinterpret_cast<void*>(aligned + length), end - (aligned + length));
  data_ = reinterpret_cast<void*>(aligned);
  mapped_ = length;
#ifdef MADV_HUGEPAGE
  madvise(data_, length, MADV_HUGEPAGE);  // a hint: ignored where huge pages are off
#endif
}

HugeBuffer::HugeBuffer(HugeBuffer&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, 0)) {}

HugeBuffer& HugeBuffer::operator=(HugeBuffer&& other) noexcept {
  if (this != &other) {
    release();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, 0);
  }
  return *this;
}

HugeBuffer::~HugeBuffer() { release(); }

void HugeBuffer::release() {
  if (!data_) return;
  if (mapped_)
    munmap(data_, mapped_);
  else
    ::operator delete(data_);
  data_ = nullptr;
}

}  // namespace taut::pibt8
