#pragma once
// The memory a reader may commit to one input file. Readers compute what a
// file's declared size would need (a MovingAI header's width x height, an
// OctoMap's node count) and refuse it before they allocate anything:
// Error(InputError), exit 30, one line naming the file.
//
// The limit defaults to 16 GiB (two thirds of a 24 GB machine, leaving room
// for the planner's own tables); the environment variable
// TAUT_MEMORY_LIMIT_MB (a positive integer, in MiB) overrides it.
#include <cstdint>
#include <string>

#include "taut/core/export.hpp"

namespace taut {

inline constexpr std::uint64_t kDefaultMemoryLimitBytes = std::uint64_t{16} << 30;
// The largest memory budget a config may give in MB (16 TiB): its byte count
// converts to a 64-bit integer exactly.
inline constexpr double kMaxBudgetMb = double(std::uint64_t{1} << 24);
inline constexpr const char* kMemoryLimitVariable = "TAUT_MEMORY_LIMIT_MB";

// The limit in bytes; throws Error(ConfigError) if TAUT_MEMORY_LIMIT_MB is set
// but is not a positive integer.
TAUT_API std::uint64_t memory_limit_bytes();

// Throws Error(InputError) "<file>: <what> needs N MiB, more than the memory
// limit of M MiB (TAUT_MEMORY_LIMIT_MB)" when `bytes` exceeds the limit.
TAUT_API void check_memory(const std::string& file, std::uint64_t bytes, const std::string& what);

}  // namespace taut
