// League of Robot Runners files (framework/src/io/lorr.cpp): each input is
// read as a problem JSON, as an agents file and as a task file on a small
// grid. The readers take paths, so the input goes to scratch files first.
#include <stdexcept>
#include <string>

#include "fuzz_target.hpp"
#include "scratch_file.hpp"
#include "taut/core/status.hpp"
#include "taut/io/lorr.hpp"
#include "taut/io/movingai.hpp"

namespace {

const taut::Grid& small_grid() {
  static const taut::Grid grid = taut::parse_movingai_map(
      "type octile\nheight 4\nwidth 8\nmap\n........\n..@@..E.\n.S......\n......@.\n", "fuzz.map");
  return grid;
}

template <class F>
void expect_input_error_or_success(F&& read) {
  try {
    read();
  } catch (const taut::Error&) {
    // refused with a message: what a reader must do with bad bytes
  }
}

}  // namespace

TAUT_FUZZ_TARGET(lorr_problem) {
  expect_input_error_or_success([&] { taut::read_lorr_problem(taut::fuzz::write_scratch(data, ".json")); });
  const std::string& text = taut::fuzz::write_scratch(data, ".txt");
  expect_input_error_or_success([&] {
    for (const taut::CellId c : taut::read_lorr_agents(text, small_grid()))
      if (!small_grid().free(c)) __builtin_trap();  // starts are free cells
  });
  expect_input_error_or_success([&] { taut::read_lorr_tasks(text, small_grid()); });
}
