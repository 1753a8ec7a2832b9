// The built-in graph source: a MovingAI .map file, named by the `file` key or
// by the command line's --map.
#include <string>

#include "builtin_plugins.hpp"
#include "taut/io/movingai.hpp"
#include "task_sources.hpp"
#include "taut/plugin/graph_source.hpp"

namespace taut {
namespace {

class MovingAiSource : public GraphSource {
 public:
  Status configure(const Params& params) override {
    file_ = params.get_path("file", "");
    return Status::success();
  }

  Status build(const GraphRequest& request, Grid& out, const Deadline&) override {
    const std::string path = request.map_path.empty() ? file_ : request.map_path;
    if (path.empty())
      return Status::error(Code::InputError, "no map given (use --map or the graph table's `file`)");
    out = read_movingai_map(path);
    return Status::success();
  }

 private:
  std::string file_;
};

const PluginDescriptor kMovingAiDescriptor = {
    kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::Graph), "movingai",
    "MovingAI .map file", []() -> Plugin* { return new MovingAiSource(); }};

}  // namespace

std::vector<const PluginDescriptor*> builtin_plugin_descriptors() {
  return {&kMovingAiDescriptor, &kLorrTaskSourceDescriptor, &kRandomTaskSourceDescriptor,
          &kTimedTaskSourceDescriptor, &kGreedyAssignerDescriptor};
}

}  // namespace taut
