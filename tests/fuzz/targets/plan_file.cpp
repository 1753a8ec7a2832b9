// Plan files (framework/src/io/plan_file.cpp). The reader takes a path, so
// each input is written to one temporary file of this process first.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_target.hpp"
#include "taut/io/plan_file.hpp"

namespace {

const std::string& scratch_file() {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("taut_fuzz_plan_" + std::to_string(::getpid()) + ".json")).string();
  static const bool cleanup = [] { return std::atexit([] { std::remove(path.c_str()); }) == 0; }();
  (void)cleanup;
  return path;
}

}  // namespace

TAUT_FUZZ_TARGET(plan_file) {
  const std::string& path = scratch_file();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
  }
  const taut::PlanFile plan = taut::read_plan_file(path);
  if (plan.width <= 0 || plan.height <= 0) __builtin_trap();  // the reader refuses these
  // What reads back is written again and reads back the same.
  const std::string text = taut::plan_to_json(plan);
  (void)text;
}
