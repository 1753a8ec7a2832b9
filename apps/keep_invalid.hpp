#pragma once
// taut plan --keep-invalid: a plan that failed validation is still written,
// with "solved": false and what the validator found, so ablations without a
// resolver (configs/smooth.toml, configs/naive_pull.toml) stay inspectable.
// The exit code stays 11 (invalid plan).
//
//   "validation": {"conflicts": N, "obstacle_hits": M, "malformed": K,
//     "pairs": [{"agents": [a, b], "first_contact": t, "depth": d, "deepest_at": t}, ...],
//     "obstacles": [{"agent": a, "time": t, "depth": d, "cell": [x, y] | null}, ...],
//     "malformed_agents": [a, ...]}
// Agents are named by their ids; depth is how far the disks (or the disk and
// the obstacle) overlap at the worst moment, in cells.
#include <string>

#include "taut/core/validator.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::cli {

// The plan file's JSON with the "validation" object added.
std::string invalid_plan_json(const PlanFile& plan, const ValidationReport& report);

// Writes it atomically to `path` (plan.solved must be false).
void write_invalid_plan(const PlanFile& plan, const ValidationReport& report, const std::string& path);

}  // namespace taut::cli
