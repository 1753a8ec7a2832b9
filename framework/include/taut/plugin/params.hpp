#pragma once
// A plugin instance's configuration: the keys of its TOML table. Every read
// marks the key as used; after configure() the pipeline reports keys nobody
// read (usually typos) as file:line:col errors. Wrong types and values that a
// plugin rejects with fail() are reported the same way.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "taut/core/export.hpp"

namespace taut {

class TAUT_API Params {
 public:
  Params();  // empty: every get returns its default
  ~Params();
  Params(const Params&);
  Params& operator=(const Params&);

  // Parses a TOML table (the text of one plugin's table, without a header),
  // for tests and for callers that build parameters in code.
  static Params from_toml(std::string_view text, std::string_view source = "<params>");

  const std::string& instance_id() const;
  bool has(std::string_view key) const;

  double get_double(std::string_view key, double fallback) const;  // ints accepted
  std::int64_t get_int(std::string_view key, std::int64_t fallback) const;
  // The same, range-checked on the full-width value before the caller
  // narrows it (an int field must not take 2^32 + 1 as 1): a value outside
  // [lo, hi] fails with `message`, or "must be in [lo, hi]" if it is empty.
  // The double form also refuses NaN and infinities.
  std::int64_t get_int(std::string_view key, std::int64_t fallback, std::int64_t lo, std::int64_t hi,
                       std::string_view message = {}) const;
  double get_double(std::string_view key, double fallback, double lo, double hi,
                    std::string_view message = {}) const;
  bool get_bool(std::string_view key, bool fallback) const;
  std::string get_string(std::string_view key, std::string fallback) const;
  std::vector<std::string> get_strings(std::string_view key) const;
  // A string naming a file or folder: a relative one is taken relative to the
  // folder of the TOML file the table came from (unchanged for from_toml
  // text and for sources without a folder).
  std::string get_path(std::string_view key, std::string fallback) const;

  // "file:line:col" of a key (or of the table if the key is absent).
  std::string where(std::string_view key) const;
  // Throws Error(ConfigError, "file:line:col: <instance>.<key>: <message>").
  [[noreturn]] void fail(std::string_view key, std::string_view message) const;

  // Keys present in the table that no get_*/has call has read.
  std::vector<std::string> unread_keys() const;

  // The framework's way in (src/plugin/params_impl.hpp); plugins have none.
  friend struct ParamsAccess;

 private:
  struct Impl;
  explicit Params(std::shared_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;
};

}  // namespace taut
