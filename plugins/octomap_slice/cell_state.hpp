#pragma once
// What a slice knows about one cell of the band.
#include <cstdint>

namespace taut::octomap_slice {

enum class CellState : std::uint8_t { Free, Occupied, Unknown };
enum class UnknownPolicy { Blocked, Free };  // how unknown cells plan

}  // namespace taut::octomap_slice
