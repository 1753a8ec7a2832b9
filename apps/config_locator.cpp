#include "config_locator.hpp"

#include <filesystem>
#include <vector>

namespace taut::cli {

namespace {

namespace fs = std::filesystem;

std::string first_existing(const fs::path& relative, const fs::path& in_share) {
  std::error_code ec;
  std::vector<fs::path> candidates{relative};
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / ".." / "share" / "taut" / in_share);
    candidates.push_back(fs::path(TAUT_SOURCE_DIR) / relative);
  }
  for (const fs::path& p : candidates)
    if (fs::exists(p, ec)) return p.lexically_normal().string();
  return candidates.front().string();
}

}  // namespace

std::string locate_config(const std::string& name) {
  return first_existing(fs::path("configs") / name, fs::path("configs") / name);
}

std::string locate_shipped(const std::string& relative) {
  const fs::path rel(relative);
  return first_existing(rel, rel.lexically_relative(*rel.begin()));
}

}  // namespace taut::cli
