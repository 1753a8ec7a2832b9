#pragma once
// What every plugin is: a configurable object with an instance id and a
// logger. The pipeline kinds (graph source, configuration generator, smoother,
// conflict resolver) and the lifelong kinds (task source, task assigner)
// derive from Plugin.
#include <memory>
#include <string>

#include <spdlog/logger.h>

#include "taut/core/export.hpp"
#include "taut/core/status.hpp"
#include "taut/plugin/params.hpp"

namespace taut {

enum class PluginKind : int {
  Graph = 1, Generator = 2, Smoother = 3, Resolver = 4,
  TaskSource = 5, Assigner = 6  // lifelong runs (taut/runtime/runner.hpp)
};
inline constexpr int kLastPluginKind = 6;
TAUT_API const char* kind_name(PluginKind k);

// Handed to configure(): who this instance is and where it logs.
struct PluginContext {
  std::string instance_id;
  std::shared_ptr<spdlog::logger> logger;  // named after the instance
};

class TAUT_API Plugin {
 public:
  virtual ~Plugin() = default;

  // Reads the instance's parameters. Called once, after set_context() and
  // before any other call. Refuse with params.fail(key, why) (a file:line:col
  // error) or an error Status.
  virtual Status configure(const Params& params) {
    (void)params;
    return Status::success();
  }

  void set_context(PluginContext context) { context_ = std::move(context); }
  const std::string& instance_id() const { return context_.instance_id; }

 protected:
  // The instance's logger (the default logger before set_context()).
  spdlog::logger& log() const;

 private:
  PluginContext context_;
};

}  // namespace taut
