#pragma once
#include "taut/core/export.hpp"

namespace taut {

// Agents are disks. Radius in cell units, in (0, 0.5).
inline constexpr double kDefaultRadius = 0.35;

struct Agent {
  int id = 0;
  double radius = kDefaultRadius;
};

}  // namespace taut
