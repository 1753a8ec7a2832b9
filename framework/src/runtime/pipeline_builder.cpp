// Reads a pipeline TOML file: the [pipeline] table, then one table per stage
// instance, each configured by its plugin. Every error names file:line:col.
#include <algorithm>
#include <filesystem>
#include <set>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <toml++/toml.h>

#include "../plugin/params_impl.hpp"
#include "pipeline_impl.hpp"

namespace taut {

namespace {

[[noreturn]] void config_error(const toml::source_region& where, const std::string& source,
                               const std::string& message) {
  throw Error(Code::ConfigError, toml_position(where, source) + ": " + message);
}

std::shared_ptr<spdlog::logger> make_logger(const std::string& name, const std::string& level) {
  static auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto logger = std::make_shared<spdlog::logger>(name, sink);
  logger->set_pattern("[%n] %l: %v");
  logger->set_level(spdlog::level::from_str(level));
  return logger;
}

const std::vector<std::string> kLogLevels = {"trace", "debug", "info", "warn", "error", "critical", "off"};

std::string read_log_level(const Params& p, const std::string& fallback) {
  std::string level = p.get_string("log_level", fallback);
  if (std::find(kLogLevels.begin(), kLogLevels.end(), level) == kLogLevels.end()) {
    std::string all;
    for (const std::string& l : kLogLevels) all += (all.empty() ? "" : ", ") + l;
    p.fail("log_level", "must be one of " + all);
  }
  return level;
}

// The one-way lanes of [pipeline]: one_way_corridors, lane_rows, lane_columns.
Lanes read_lanes(const Params& p) {
  const bool on = p.get_bool("one_way_corridors", false);
  std::int64_t count[2] = {1, 1};
  const char* keys[2] = {"lane_rows", "lane_columns"};
  for (int k = 0; k < 2; ++k) {
    if (!p.has(keys[k])) continue;
    if (!on) p.fail(keys[k], "needs one_way_corridors = true");
    count[k] = p.get_int(keys[k], 1);
    if (count[k] < 0 || count[k] > 1000000) p.fail(keys[k], "must be in 0 .. 1000000 (0: corridor by corridor)");
  }
  return Lanes::of(on, int(count[0]), int(count[1]));
}

// Keys a stage table may no longer hold, and where they went.
bool moved_to_pipeline(const std::string& key) {
  return key == "one_way_corridors" || key == "lane_rows" || key == "lane_columns";
}

// Reads [pipeline]; returns the stage ids in order.
std::vector<std::string> read_settings(const Params& p, PipelineSettings& s, Registry& registry,
                                       const std::string& source) {
  std::vector<std::string> stages = p.get_strings("stages");
  if (!p.has("stages") || stages.empty()) p.fail("stages", "must list the stage tables to run, in order");
  s.radius = p.get_double("radius", s.radius);
  if (!(s.radius > 0.0 && s.radius < 0.5)) p.fail("radius", "must be in (0, 0.5)");
  s.time_limit = p.get_double("time_limit", s.time_limit);
  if (!(s.time_limit > 0.0)) p.fail("time_limit", "must be positive (seconds)");
  s.log_level = read_log_level(p, s.log_level);
  s.lanes = read_lanes(p);
  const std::filesystem::path base = std::filesystem::path(source).parent_path();
  for (const std::string& dir : p.get_strings("plugin_path")) {
    const std::filesystem::path folder =
        std::filesystem::path(dir).is_absolute() ? std::filesystem::path(dir) : base / dir;
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
      p.fail("plugin_path", "'" + folder.string() + "' is not a folder");
    registry.add_search_path(folder);
  }
  for (const std::string& key : p.unread_keys()) p.fail(key, "unknown key in [pipeline]");
  return stages;
}

void configure_stage(Stage& stage, const Params& params, const std::string& level) {
  stage.plugin->set_context({stage.id, make_logger(stage.id, level)});
  Status st;
  try {
    st = stage.plugin->configure(params);
  } catch (const Error& e) {
    throw;  // already names file:line:col
  } catch (const std::exception& e) {
    throw Error(Code::PluginError, params.where("type") + ": " + stage.id + ": plugin '" +
                                       stage.type + "' threw while configuring: " + e.what());
  } catch (...) {
    throw Error(Code::PluginError, params.where("type") + ": " + stage.id + ": plugin '" +
                                       stage.type + "' threw while configuring");
  }
  if (!st.ok()) throw Error(st.code, params.where("type") + ": " + stage.id + ": " + st.message);
  for (const std::string& key : params.unread_keys()) {
    if (moved_to_pipeline(key))
      params.fail(key, "one-way lanes belong to the problem: set one_way_corridors, lane_rows and "
                       "lane_columns in [pipeline], for every stage and the validator alike");
    params.fail(key, "unknown key (plugin '" + stage.type + "' does not read it)");
  }
}

}  // namespace

std::unique_ptr<PipelineAccess::Impl> build_pipeline(const std::string& text, const std::string& source,
                                               Registry& registry,
                                               const std::vector<std::string>& foreign_tables) {
  auto doc = std::make_shared<toml::table>();
  try {
    *doc = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    config_error(e.source(), source, std::string(e.description()));
  }
  auto impl = std::make_unique<PipelineAccess::Impl>();
  impl->source = source;
  const toml::table* top = (*doc)["pipeline"].as_table();
  if (!top) config_error(doc->source(), source, "missing [pipeline] table");
  const Params pipeline_params = make_params(doc, *top, "pipeline", source);
  const std::vector<std::string> ids = read_settings(pipeline_params, impl->settings, registry, source);
  registry.set_logger(make_logger("plugins", impl->settings.log_level));
  registry.scan();  // indexes; create() below opens only the modules of the stages

  std::set<std::string> seen;
  for (const auto& [key, node] : *doc) {
    if (key.str() == "pipeline") continue;
    if (std::find(foreign_tables.begin(), foreign_tables.end(), key.str()) != foreign_tables.end())
      continue;
    if (std::find(ids.begin(), ids.end(), key.str()) == ids.end())
      config_error(key.source(), source, "[" + std::string(key.str()) +
                                             "] is not a stage; add it to pipeline.stages or remove it");
  }
  int last_kind = 0, generators = 0;
  for (const std::string& id : ids) {
    if (!seen.insert(id).second) pipeline_params.fail("stages", "lists '" + id + "' twice");
    const toml::table* t = (*doc)[id].as_table();
    if (!t) pipeline_params.fail("stages", "names '" + id + "' but there is no [" + id + "] table");
    const Params params = make_params(doc, *t, id, source);
    Stage stage;
    stage.id = id;
    stage.type = params.get_string("type", "");
    if (stage.type.empty()) params.fail("type", "every stage needs type = \"<plugin type>\"");
    const PluginInfo* info = registry.find(stage.type);
    if (!info)
      throw Error(Code::PluginError, params.where("type") + ": " + id + ": " +
                                         registry.unknown_type_message(stage.type));
    stage.kind = info->kind;
    if (static_cast<int>(stage.kind) > static_cast<int>(PluginKind::Resolver))
      params.fail("type", std::string("a ") + kind_name(stage.kind) + " is not a pipeline stage");
    const int k = static_cast<int>(stage.kind);
    if (k < last_kind || (k == last_kind && k <= static_cast<int>(PluginKind::Generator)))
      params.fail("type", std::string("a ") + kind_name(stage.kind) +
                              " cannot come here; stages run graph?, generator, smoother*, resolver*");
    last_kind = k;
    if (stage.kind == PluginKind::Generator) ++generators;
    try {
      stage.plugin = registry.create(stage.type, stage.kind);
    } catch (const Error& e) {
      throw Error(e.code(), params.where("type") + ": " + id + ": " + e.what());
    }
    configure_stage(stage, params, read_log_level(params, impl->settings.log_level));
    if (stage.kind == PluginKind::Graph) {
      impl->graph = std::dynamic_pointer_cast<GraphSource>(stage.plugin);
      impl->graph_id = id;
      impl->has_graph_stage = true;
    } else {
      impl->stages.push_back(std::move(stage));
    }
  }
  if (generators != 1) pipeline_params.fail("stages", "must contain exactly one generator stage");
  if (!impl->graph) {
    Stage builtin{"graph", "movingai", PluginKind::Graph, registry.create("movingai", PluginKind::Graph)};
    builtin.plugin->set_context({"graph", make_logger("graph", impl->settings.log_level)});
    builtin.plugin->configure(Params());
    impl->graph = std::dynamic_pointer_cast<GraphSource>(builtin.plugin);
  }
  return impl;
}

}  // namespace taut
