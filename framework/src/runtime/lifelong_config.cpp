#include "taut/runtime/lifelong_config.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>
#include <toml++/toml.h>

#include "../plugin/params_impl.hpp"

namespace taut {

namespace {

const std::vector<std::string> kTables = {"runner", "tasks", "assigner"};

RunnerOptions read_runner(const Params& p, std::int64_t& steps) {
  RunnerOptions o;
  o.window = int(p.get_int("window", o.window));
  if (o.window < 1) p.fail("window", "must be >= 1 (steps)");
  o.replan_every = int(p.get_int("replan_every", o.replan_every));
  if (o.replan_every < 1) p.fail("replan_every", "must be >= 1 (steps)");
  if (o.replan_every > o.window)
    p.fail("replan_every", "must not exceed window (" + std::to_string(o.window) + ")");
  const std::string early = p.get_string("replan_early", "goal");
  if (early == "off") o.replan_early = ReplanEarly::Off;
  else if (early == "assign") o.replan_early = ReplanEarly::Assign;
  else if (early == "goal") o.replan_early = ReplanEarly::Goal;
  else p.fail("replan_early", "must be \"off\", \"assign\" or \"goal\"");
  o.park_idle = p.get_bool("park_idle", o.park_idle);
  o.stall_steps = int(p.get_int("stall_steps", o.stall_steps));
  if (o.stall_steps < 1) p.fail("stall_steps", "must be >= 1");
  o.escape_steps = int(p.get_int("escape_steps", o.escape_steps));
  if (o.escape_steps < 0) p.fail("escape_steps", "must be >= 0 (0: off)");
  o.escape_for = int(p.get_int("escape_for", o.escape_for));
  if (o.escape_for < 1) p.fail("escape_for", "must be >= 1");
  o.escape_detour = p.get_bool("escape_detour", o.escape_detour);
  o.connectivity = int(p.get_int("connectivity", o.connectivity));
  if (o.connectivity != 4 && o.connectivity != 8) p.fail("connectivity", "must be 4 or 8");
  o.table_cache_mb = p.get_double("table_cache_mb", o.table_cache_mb);
  if (!(o.table_cache_mb > 0.0)) p.fail("table_cache_mb", "must be > 0");
  const std::int64_t lag = p.get_int("max_lag", o.max_lag);
  if (lag < 0 || lag > 1000000) p.fail("max_lag", "must be 0..1000000 (steps)");
  o.max_lag = int(lag);
  o.hold_laggards = p.get_bool("hold_laggards", o.hold_laggards);
  o.replan_after_delay = p.get_bool("replan_after_delay", o.replan_after_delay);
  (void)p.get_string("problem", "");  // read by lifelong_default_problem()
  steps = p.get_int("steps", steps);
  if (steps < 1) p.fail("steps", "must be >= 1");
  for (const std::string& key : p.unread_keys()) p.fail(key, "unknown key in [runner]");
  return o;
}

template <class Interface>
std::shared_ptr<Interface> make_plugin(const Params& p, const std::string& id, Registry& registry) {
  const std::string type = p.get_string("type", "");
  if (type.empty()) p.fail("type", "needs type = \"<plugin type>\"");
  const PluginInfo* info = registry.find(type);
  if (!info)
    throw Error(Code::PluginError, p.where("type") + ": " + id + ": " + registry.unknown_type_message(type));
  if (info->kind != Interface::kKind)
    p.fail("type", "'" + type + "' is a " + kind_name(info->kind) + ", not a " + kind_name(Interface::kKind));
  std::shared_ptr<Interface> plugin = registry.create<Interface>(type);
  plugin->set_context({id, spdlog::default_logger()});
  const Status st = plugin->configure(p);
  if (!st.ok()) throw Error(st.code, p.where("type") + ": " + id + ": " + st.message);
  for (const std::string& key : p.unread_keys())
    p.fail(key, "unknown key (plugin '" + type + "' does not read it)");
  return plugin;
}

}  // namespace

std::string lifelong_default_problem(const std::string& path) {
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw Error(Code::ConfigError, toml_position(e.source(), path) + ": " + std::string(e.description()));
  }
  const auto problem = doc["runner"]["problem"].value<std::string>();
  if (!problem || problem->empty()) return {};
  const std::filesystem::path p(*problem);
  return p.is_absolute() ? *problem : (std::filesystem::path(path).parent_path() / p).lexically_normal().string();
}

LifelongConfig load_lifelong_config(const std::string& path, Registry& registry,
                                    const std::vector<ConfigOverride>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(Code::ConfigError, path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // The stages first: this also scans the plugin folders.
  LifelongConfig c{path, {}, 1000, Pipeline::from_string(text, path, registry, kTables), {}, {}};
  auto doc = std::make_shared<toml::table>(toml::parse(text, path));  // parsed fine above
  for (const ConfigOverride& o : overrides) {
    if (!(*doc)[o.table].as_table()) doc->insert_or_assign(o.table, toml::table{});
    toml::table& t = *(*doc)[o.table].as_table();
    // Another plugin type: the config's keys were for the old one.
    if (o.key == "type" && std::holds_alternative<std::string>(o.value) &&
        t["type"].value<std::string>() != std::get<std::string>(o.value))
      t.clear();
    std::visit([&](const auto& v) { t.insert_or_assign(o.key, v); }, o.value);
  }
  for (const std::string& name : kTables)
    if (!(*doc)[name].as_table()) doc->insert_or_assign(name, toml::table{});
  c.runner = read_runner(make_params(doc, *(*doc)["runner"].as_table(), "runner", path), c.steps);
  if (!(*doc)["tasks"].as_table()->contains("type"))
    throw Error(Code::ConfigError, path + ": [tasks] needs type = \"lorr\", \"random\", \"timed_file\" or a plugin");
  if (!(*doc)["assigner"].as_table()->contains("type")) (*doc)["assigner"].as_table()->insert("type", "greedy");
  c.source = make_plugin<TaskSource>(make_params(doc, *(*doc)["tasks"].as_table(), "tasks", path), "tasks", registry);
  c.assigner =
      make_plugin<TaskAssigner>(make_params(doc, *(*doc)["assigner"].as_table(), "assigner", path), "assigner", registry);
  return c;
}

}  // namespace taut
