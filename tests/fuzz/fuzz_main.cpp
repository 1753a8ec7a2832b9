// libFuzzer entry point for the one target linked with it: taut::Error is
// the reader refusing the input, which is fine; anything else escapes and
// libFuzzer reports it as a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_target.hpp"
#include "taut/core/status.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const taut::fuzz::Run run = [] {
    if (taut::fuzz::targets().size() != 1) {
      std::fprintf(stderr, "fuzz: expected one target, found %zu\n", taut::fuzz::targets().size());
      std::abort();
    }
    return taut::fuzz::targets().front().run;
  }();
  try {
    run(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const taut::Error&) {
  }
  return 0;
}
