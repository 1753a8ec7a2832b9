#include "config_locator.hpp"

#include <filesystem>
#include <vector>

namespace taut::cli {

std::string locate_config(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> candidates{fs::path("configs") / name};
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / ".." / "share" / "taut" / "configs" / name);
    candidates.push_back(fs::path(TAUT_SOURCE_DIR) / "configs" / name);
  }
  for (const fs::path& p : candidates)
    if (fs::exists(p, ec)) return p.lexically_normal().string();
  return candidates.front().string();
}

}  // namespace taut::cli
