#pragma once
// The seed flags (plan and run --seed S, bench --seeds S,...): unsigned 64-bit
// integers. A negative value is a usage error, never wrapped to a huge seed.
#include <CLI/CLI.hpp>

namespace taut::cli {

// Refuses anything but decimal digits (a sign included), one value at a time.
CLI::Validator non_negative_integer();

}  // namespace taut::cli
