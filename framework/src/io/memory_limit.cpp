#include "taut/io/memory_limit.hpp"

#include <charconv>
#include <cstdlib>
#include <string_view>

#include "taut/core/status.hpp"

namespace taut {

std::uint64_t memory_limit_bytes() {
  const char* text = std::getenv(kMemoryLimitVariable);
  if (text == nullptr || *text == '\0') return kDefaultMemoryLimitBytes;
  const std::string_view s(text);
  std::uint64_t mib = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), mib);
  // Above 2^43 MiB the byte count would not fit in 64 bits.
  if (ec != std::errc() || end != s.data() + s.size() || mib == 0 || mib > (std::uint64_t{1} << 43))
    throw Error(Code::ConfigError, std::string(kMemoryLimitVariable) + " '" + std::string(s.substr(0, 40)) +
                                       "' is not a positive number of MiB");
  return mib << 20;
}

void check_memory(const std::string& file, std::uint64_t bytes, const std::string& what) {
  const std::uint64_t limit = memory_limit_bytes();
  if (bytes <= limit) return;
  const auto mib = [](std::uint64_t b) { return std::to_string((b >> 20) + ((b & ((1u << 20) - 1)) != 0)); };
  throw Error(Code::InputError, file + ": " + what + " needs " + mib(bytes) + " MiB, more than the memory limit of " +
                                    mib(limit) + " MiB (" + kMemoryLimitVariable + ")");
}

}  // namespace taut
