#pragma once
// One fuzz target per reader: a function that feeds arbitrary bytes to the
// reader. The reader may accept them or throw taut::Error; anything else (a
// crash, a sanitizer report, another exception) is a bug. The same targets
// back the libFuzzer programs (fuzz_main.cpp, clang only) and the regression
// replay in the normal test suite (fuzz_replay.cpp).
//
//   TAUT_FUZZ_TARGET(movingai_map) { taut::parse_movingai_map(std::string(data), "fuzz.map"); }
#include <string_view>
#include <vector>

namespace taut::fuzz {

using Run = void (*)(std::string_view data);

struct Target {
  const char* name;
  Run run;
};

// Every target linked into the program, in link order.
inline std::vector<Target>& targets() {
  static std::vector<Target> all;
  return all;
}

struct Registration {
  Registration(const char* name, Run run) { targets().push_back({name, run}); }
};

}  // namespace taut::fuzz

#define TAUT_FUZZ_TARGET(name)                                                          \
  static void taut_fuzz_run_##name(std::string_view data);                              \
  static const ::taut::fuzz::Registration taut_fuzz_registration_##name(#name,          \
                                                                        taut_fuzz_run_##name); \
  static void taut_fuzz_run_##name([[maybe_unused]] std::string_view data)
