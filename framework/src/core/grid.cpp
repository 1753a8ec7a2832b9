#include "taut/core/grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace taut {

Grid::Grid(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("grid size must be positive");
  blocked_.assign(static_cast<std::size_t>(width) * height, 0);
}

std::size_t Grid::free_count() const {
  return static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), 0));
}

void Grid::set_unknown(int x, int y, bool value) {
  if (unknown_.empty()) {
    if (!value) return;
    unknown_.assign(blocked_.size(), 0);
  }
  unknown_[index(x, y)] = value ? 1 : 0;
}

}  // namespace taut
