// Plan files (framework/src/io/plan_file.cpp). The reader takes a path, so
// each input is written to a scratch file first.
#include <string>

#include "fuzz_target.hpp"
#include "scratch_file.hpp"
#include "taut/io/plan_file.hpp"

TAUT_FUZZ_TARGET(plan_file) {
  const taut::PlanFile plan = taut::read_plan_file(taut::fuzz::write_scratch(data, ".json"));
  if (plan.width <= 0 || plan.height <= 0) __builtin_trap();  // the reader refuses these
  // What reads back is written again.
  const std::string text = taut::plan_to_json(plan);
  (void)text;
}
