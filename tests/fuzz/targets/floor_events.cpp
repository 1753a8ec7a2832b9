// Events files and delay files (framework/src/io/floor_events.cpp): each input
// is read as both, for a 9 x 4 map and 5 agents. What is read must lie inside
// the map and the team.
#include <string>

#include "fuzz_target.hpp"
#include "scratch_file.hpp"
#include "taut/core/status.hpp"
#include "taut/io/floor_events.hpp"

TAUT_FUZZ_TARGET(floor_events) {
  static const taut::Grid grid(9, 4);
  const std::string& path = taut::fuzz::write_scratch(data, ".txt");
  try {
    for (const taut::FloorEvent& e : taut::read_floor_events(path, grid, 5)) {
      if (e.step < 0 || e.line < 1) __builtin_trap();
      if (e.kind == taut::FloorEvent::Kind::Fail) {
        if (e.agent < 0 || e.agent >= 5 || e.duration == 0 || e.duration < -1) __builtin_trap();
      } else if (e.x < 0 || e.y < 0 || e.w < 1 || e.h < 1 || e.x + e.w > 9 || e.y + e.h > 4) {
        __builtin_trap();
      }
    }
  } catch (const taut::Error&) {
  }
  try {
    for (const taut::DelayEvent& d : taut::read_delay_file(path, 5))
      if (d.step < 0 || d.agent < 0 || d.agent >= 5 || d.duration < 1) __builtin_trap();
  } catch (const taut::Error&) {
  }
}
