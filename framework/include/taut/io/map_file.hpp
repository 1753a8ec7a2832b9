#pragma once
// A map named by path: a ROS map_server `.yaml` (taut/io/ros_map.hpp) or a
// MovingAI `.map` (taut/io/movingai.hpp, any other extension). Every command
// and the built-in graph source read maps through this.
#include <string>

#include "taut/core/grid.hpp"
#include "taut/io/ros_map.hpp"

namespace taut {

TAUT_API bool is_ros_map_path(const std::string& path);  // ends in .yaml or .yml
TAUT_API Grid read_map(const std::string& path, UnknownCells unknown = UnknownCells::Blocked);

}  // namespace taut
