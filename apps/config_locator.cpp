#include "config_locator.hpp"

#include <filesystem>
#include <vector>

#ifndef TAUT_DATA_RELATIVE_DIR
#define TAUT_DATA_RELATIVE_DIR "../share/taut"
#endif

namespace taut::cli {

namespace fs = std::filesystem;

std::string data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path() / TAUT_DATA_RELATIVE_DIR).lexically_normal().string();
}

std::string locate_config(const std::string& name) {
  std::vector<fs::path> candidates;
  if (const std::string d = data_dir(); !d.empty()) candidates.push_back(fs::path(d) / "configs" / name);
  candidates.push_back(fs::path("configs") / name);
  std::error_code ec;
  for (const fs::path& p : candidates)
    if (fs::exists(p, ec)) return p.lexically_normal().string();
  return candidates.front().string();
}

}  // namespace taut::cli
