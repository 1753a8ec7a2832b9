#pragma once
// For readers that take a path: each fuzz input is written to one temporary
// file of this process (per extension), removed at exit.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>

namespace taut::fuzz {

inline const std::string& write_scratch(std::string_view data, const std::string& ext) {
  static std::map<std::string, std::string> paths;
  auto [it, added] = paths.try_emplace(ext);
  if (added) {
    it->second = (std::filesystem::temp_directory_path() /
                  ("taut_fuzz_" + std::to_string(::getpid()) + ext))
                     .string();
    static const bool cleanup = [] {
      return std::atexit([] {
        for (const auto& [e, p] : paths) std::remove(p.c_str());
      }) == 0;
    }();
    (void)cleanup;
  }
  std::ofstream out(it->second, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  return it->second;
}

}  // namespace taut::fuzz
