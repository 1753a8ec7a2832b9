#pragma once
// Inside the framework: Params over a toml++ table.
#include <memory>
#include <set>
#include <string>

#include <toml++/toml.h>

#include "taut/plugin/params.hpp"

namespace taut {

struct Params::Impl {
  std::shared_ptr<toml::table> document;  // keeps the parsed file alive
  const toml::table* table = nullptr;     // this instance's table (inside document)
  std::string instance_id;
  std::string source;                     // file name for messages
  mutable std::set<std::string, std::less<>> read;
};

// Builds and reads Params' private state.
struct ParamsAccess {
  using Impl = Params::Impl;
  static Params make(std::shared_ptr<Impl> impl) { return Params(std::move(impl)); }
};

// "file:line:col" of a toml node.
std::string toml_position(const toml::source_region& where, const std::string& fallback_source);

// Params for `table` (owned by `document`).
Params make_params(std::shared_ptr<toml::table> document, const toml::table& table,
                   std::string instance_id, std::string source);

}  // namespace taut
