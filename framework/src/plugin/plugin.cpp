#include "taut/plugin/plugin.hpp"

#include <spdlog/spdlog.h>

namespace taut {

const char* kind_name(PluginKind k) {
  switch (k) {
    case PluginKind::Graph: return "graph";
    case PluginKind::Generator: return "generator";
    case PluginKind::Smoother: return "smoother";
    case PluginKind::Resolver: return "resolver";
    case PluginKind::TaskSource: return "task source";
    case PluginKind::Assigner: return "task assigner";
  }
  return "unknown";
}

spdlog::logger& Plugin::log() const {
  if (context_.logger) return *context_.logger;
  return *spdlog::default_logger_raw();
}

}  // namespace taut
