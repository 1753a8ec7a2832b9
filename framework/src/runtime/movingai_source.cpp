// The built-in graph source: a MovingAI .map file or a ROS map_server .yaml,
// named by the `file` key or by the command line's --map. `unknown` ("blocked",
// the default, or "free") says how a ROS map's unknown cells plan.
#include <string>

#include "builtin_plugins.hpp"
#include "taut/io/map_file.hpp"
#include "task_sources.hpp"
#include "taut/plugin/graph_source.hpp"

namespace taut {
namespace {

class MovingAiSource : public GraphSource {
 public:
  Status configure(const Params& params) override {
    file_ = params.get_path("file", "");
    const std::string unknown = params.get_string("unknown", "blocked");
    if (unknown != "blocked" && unknown != "free") params.fail("unknown", "must be \"blocked\" or \"free\"");
    unknown_ = unknown == "free" ? UnknownCells::Free : UnknownCells::Blocked;
    return Status::success();
  }

  Status build(const GraphRequest& request, Grid& out, const Deadline&) override {
    const std::string path = request.map_path.empty() ? file_ : request.map_path;
    if (path.empty())
      return Status::error(Code::InputError, "no map given (use --map or the graph table's `file`)");
    out = read_map(path, unknown_);
    return Status::success();
  }

 private:
  std::string file_;
  UnknownCells unknown_ = UnknownCells::Blocked;
};

const PluginDescriptor kMovingAiDescriptor = {
    kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::Graph), "movingai",
    "MovingAI .map or ROS map_server .yaml file", []() -> Plugin* { return new MovingAiSource(); }};

}  // namespace

std::vector<const PluginDescriptor*> builtin_plugin_descriptors() {
  return {&kMovingAiDescriptor, &kLorrTaskSourceDescriptor, &kRandomTaskSourceDescriptor,
          &kTimedTaskSourceDescriptor, &kGreedyAssignerDescriptor};
}

}  // namespace taut
