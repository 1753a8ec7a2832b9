// A map by path: ROS map_server YAML or MovingAI.
#include "taut/io/map_file.hpp"

#include <filesystem>

#include "taut/io/movingai.hpp"

namespace taut {

bool is_ros_map_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

Grid read_map(const std::string& path, UnknownCells unknown) {
  return is_ros_map_path(path) ? read_ros_map(path, unknown) : read_movingai_map(path);
}

}  // namespace taut
