#include "taut/core/status.hpp"

namespace taut {

const char* code_name(Code c) {
  switch (c) {
    case Code::Ok: return "ok";
    case Code::NoSolution: return "no solution";
    case Code::InvalidPlan: return "invalid plan";
    case Code::Timeout: return "time limit";
    case Code::Cancelled: return "cancelled";
    case Code::OutOfMemory: return "out of memory";
    case Code::InputError: return "input error";
    case Code::ConfigError: return "config error";
    case Code::PluginError: return "plugin error";
    case Code::UsageError: return "usage error";
    case Code::InternalError: return "internal error";
  }
  return "unknown";
}

std::string Status::describe() const {
  if (stage.empty()) return message;
  return stage + ": " + message;
}

}  // namespace taut
