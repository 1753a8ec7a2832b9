#pragma once
// One finished `taut plan` child -> one results row: the run's key, how it
// ended (status, exit code, signal or time-out), the plan file's stats when
// it wrote one, its wall time and peak memory.
#include <string>

#include "child_process.hpp"
#include "results_csv.hpp"
#include "sweep.hpp"

namespace taut::cli {

// Status words: solved, no_solution, invalid, time_limit, cancelled,
// out_of_memory (exit 22, or killed by the sweep over --mem), error (any
// other exit code), timeout (killed by the sweep at its deadline), crashed
// (ended by a signal).
std::string status_word(const ChildExit& e);

// `plan_path` may not exist (the run wrote nothing); `log_path` holds the
// child's stdout and stderr (its last line becomes the message on failure).
ResultRow make_row(const Run& run, const ChildExit& e, const std::string& plan_path,
                   const std::string& log_path);

}  // namespace taut::cli
