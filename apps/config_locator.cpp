#include "config_locator.hpp"

#include <filesystem>
#include <vector>

#ifndef TAUT_DATA_RELATIVE_DIR
#define TAUT_DATA_RELATIVE_DIR "../share/taut"
#endif

namespace taut::cli {

namespace fs = std::filesystem;

namespace {

// The first candidate that exists, else the first candidate (so an error
// names where taut looked).
std::string first_existing(const std::vector<fs::path>& candidates) {
  std::error_code ec;
  for (const fs::path& p : candidates)
    if (fs::exists(p, ec)) return p.lexically_normal().string();
  return candidates.front().string();
}

}  // namespace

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
  return first_existing(candidates);
}

std::string locate_named_config(const std::string& name_or_path) {
  std::error_code ec;
  const fs::path p(name_or_path);
  const bool is_path = name_or_path.find('/') != std::string::npos || p.extension() == ".toml";
  if (is_path || name_or_path.empty() || fs::exists(p, ec)) return name_or_path;
  const std::string bundled = locate_config(name_or_path + ".toml");
  return fs::exists(bundled, ec) ? bundled : name_or_path;
}

std::string locate_shipped(const std::string& relative) {
  const fs::path rel(relative);
  std::vector<fs::path> candidates;
  if (const std::string d = data_dir(); !d.empty())
    candidates.push_back(fs::path(d) / rel.lexically_relative(*rel.begin()));
  candidates.push_back(rel);
  return first_existing(candidates);
}

}  // namespace taut::cli
