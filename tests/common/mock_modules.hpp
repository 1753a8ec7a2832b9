#pragma once
// Where the tests' mock plugin modules are, copies of them to break, and why
// a registry refused one.
#include <filesystem>
#include <string>

#include "common/io_helpers.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::test_support {

// tests/fixtures/plugins: taut_<name>.so.
inline std::string mock_module(const std::string& name) {
  return std::string(TAUT_MOCK_PLUGIN_DIR) + "/taut_" + name + ".so";
}

// The hostile mocks, in a folder no test scans whole.
inline std::string hostile_module(const std::string& name) {
  return std::string(TAUT_MOCK_PLUGIN_DIR) + "/hostile/taut_hostile_" + name + ".so";
}

// A copy of `from` in `dir`, named `name`.
inline std::string copy_into(const TempDir& dir, const std::string& from, const std::string& name) {
  std::filesystem::copy_file(from, dir.file(name), std::filesystem::copy_options::overwrite_existing);
  return dir.file(name);
}

// The reason the registry gave for refusing a file whose path holds `file_part` ("" if none).
inline std::string reason_for(const Registry& r, const std::string& file_part) {
  for (const auto& b : r.broken())
    if (b.file.find(file_part) != std::string::npos) return b.reason;
  return "";
}

}  // namespace taut::test_support
