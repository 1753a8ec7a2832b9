#pragma once
// A flat hash map from a (time step, cell) key to a 64-bit value, for the
// refiner's space-time searches (space_time_astar.hpp) and its occupancy
// index (occupancy_index.hpp). Open addressing with linear probing and
// backward-shift deletion (no tombstones), capacity a power of two kept
// below half full, so a lookup touches one or two cache lines.
#include <cstdint>
#include <vector>

namespace taut::pibt8 {

class CellTimeMap {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);

  static std::uint64_t key(std::int64_t t, std::uint32_t cell) {
    return std::uint64_t(t) << 32 | cell;
  }

  explicit CellTimeMap(std::size_t capacity = 64) { reset(capacity); }

  // Forgets everything; room for `expected` entries without growing.
  void reset(std::size_t expected) {
    std::size_t cap = 64;
    while (cap < 2 * expected) cap *= 2;
    keys_.assign(cap, kEmpty);
    values_.assign(cap, 0);
    size_ = 0;
  }
  void clear() {
    if (size_ == 0) return;
    std::fill(keys_.begin(), keys_.end(), kEmpty);
    size_ = 0;
  }
  std::size_t size() const { return size_; }

  // The value of k, or nullptr.
  const std::uint64_t* find(std::uint64_t k) const {
    for (std::size_t s = slot(k);; s = (s + 1) & mask()) {
      if (keys_[s] == k) return &values_[s];
      if (keys_[s] == kEmpty) return nullptr;
    }
  }
  std::uint64_t* find(std::uint64_t k) {
    return const_cast<std::uint64_t*>(static_cast<const CellTimeMap*>(this)->find(k));
  }
  // Inserts or overwrites.
  void put(std::uint64_t k, std::uint64_t v) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    std::size_t s = slot(k);
    while (keys_[s] != kEmpty && keys_[s] != k) s = (s + 1) & mask();
    if (keys_[s] == kEmpty) ++size_;
    keys_[s] = k;
    values_[s] = v;
  }
  // Removes k if present (backward-shift: later entries of its run move up).
  void erase(std::uint64_t k) {
    std::size_t s = slot(k);
    while (keys_[s] != k) {
      if (keys_[s] == kEmpty) return;
      s = (s + 1) & mask();
    }
    for (std::size_t hole = s, n = (s + 1) & mask();; n = (n + 1) & mask()) {
      if (keys_[n] == kEmpty) {
        keys_[hole] = kEmpty;
        break;
      }
      const std::size_t home = slot(keys_[n]);
      // Move n into the hole unless its home lies cyclically in (hole, n].
      if (((n - home) & mask()) >= ((n - hole) & mask())) {
        keys_[hole] = keys_[n];
        values_[hole] = values_[n];
        hole = n;
      }
    }
    --size_;
  }

 private:
  std::size_t mask() const { return keys_.size() - 1; }
  std::size_t slot(std::uint64_t k) const {
    k ^= k >> 31;
    k *= 0x9E3779B97F4A7C15ull;
    return std::size_t(k >> 20) & mask();
  }
  void grow() {
    std::vector<std::uint64_t> keys(keys_.size() * 2, kEmpty), values(keys_.size() * 2, 0);
    keys.swap(keys_);
    values.swap(values_);
    size_ = 0;
    for (std::size_t s = 0; s < keys.size(); ++s)
      if (keys[s] != kEmpty) put(keys[s], values[s]);
  }

  std::vector<std::uint64_t> keys_, values_;
  std::size_t size_ = 0;
};

}  // namespace taut::pibt8
