#pragma once
// Outcomes and errors. Codes are banded like Fast Downward's exit codes and
// `taut` exits with the code itself:
//   0 solved; 1x no solution; 2x resource limits; 3x input, config, plugin.
#include <stdexcept>
#include <string>

#include "taut/core/export.hpp"

namespace taut {

enum class Code : int {
  Ok = 0,
  NoSolution = 10,     // the generator stopped before every agent reached its goal
  InvalidPlan = 11,    // the final plan failed validation (never reported as solved)
  Timeout = 20,        // the deadline passed
  Cancelled = 21,      // the cancel flag was raised
  OutOfMemory = 22,
  InputError = 30,     // map, scenario, plan or OctoMap file, or query
  ConfigError = 31,    // pipeline TOML
  PluginError = 32,    // plugin missing, broken, refused, or threw
  UsageError = 33,     // command-line arguments
  InternalError = 39,
};

TAUT_API const char* code_name(Code c);

struct TAUT_API Status {
  Code code = Code::Ok;
  std::string message;
  std::string stage;  // the pipeline stage (plugin instance id) that failed

  bool ok() const { return code == Code::Ok; }
  static Status success() { return {}; }
  static Status error(Code c, std::string msg) { return {c, std::move(msg), {}}; }
  // "stage: message" or just the message.
  std::string describe() const;
};

// Thrown by the framework's readers and by Params; the pipeline turns it into
// a Status naming the stage.
class TAUT_API Error : public std::runtime_error {
 public:
  Error(Code code, const std::string& message) : std::runtime_error(message), code_(code) {}
  Code code() const { return code_; }

 private:
  Code code_;
};

}  // namespace taut
