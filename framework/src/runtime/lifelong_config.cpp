#include "taut/runtime/lifelong_config.hpp"

#include <filesystem>
#include <limits>

#include <spdlog/spdlog.h>
#include <toml++/toml.h>

#include "../plugin/params_impl.hpp"
#include "taut/io/input_file.hpp"
#include "taut/io/memory_limit.hpp"

namespace taut {

namespace {

const std::vector<std::string> kTables = {"runner", "tasks", "assigner"};

// An integer key in [lo, hi], checked on its full 64-bit value before it is narrowed.
int bounded_int(const Params& p, const char* key, int fallback, std::int64_t lo, std::int64_t hi,
                const std::string& unit) {
  const std::int64_t v = p.get_int(key, fallback);
  if (v < lo || v > hi)
    p.fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (" + unit + ")");
  return int(v);
}

RunnerOptions read_runner(const Params& p, std::int64_t& steps) {
  using L = LifelongLimits;
  RunnerOptions o;
  o.window = bounded_int(p, "window", o.window, 1, L::kMaxWindow, "steps");
  o.replan_every = bounded_int(p, "replan_every", o.replan_every, 1, L::kMaxWindow, "steps");
  if (o.replan_every > o.window)
    p.fail("replan_every", "must not exceed window (" + std::to_string(o.window) + ")");
  const std::string early = p.get_string("replan_early", "goal");
  if (early == "off") o.replan_early = ReplanEarly::Off;
  else if (early == "assign") o.replan_early = ReplanEarly::Assign;
  else if (early == "goal") o.replan_early = ReplanEarly::Goal;
  else p.fail("replan_early", "must be \"off\", \"assign\" or \"goal\"");
  o.park_idle = p.get_bool("park_idle", o.park_idle);
  o.stall_steps = bounded_int(p, "stall_steps", o.stall_steps, 1, L::kMaxSteps, "steps");
  o.escape_steps = bounded_int(p, "escape_steps", o.escape_steps, 0, L::kMaxSteps, "steps; 0: off");
  o.escape_for = bounded_int(p, "escape_for", o.escape_for, 1, L::kMaxWindow, "steps");
  o.escape_detour = p.get_bool("escape_detour", o.escape_detour);
  const std::int64_t connectivity = p.get_int("connectivity", o.connectivity);
  if (connectivity != 4 && connectivity != 8) p.fail("connectivity", "must be 4 or 8");
  o.connectivity = int(connectivity);
  o.table_cache_mb = p.get_double("table_cache_mb", o.table_cache_mb);
  if (!(o.table_cache_mb > 0.0 && o.table_cache_mb <= L::kMaxTableCacheMb))
    p.fail("table_cache_mb", "must be in (0, " + std::to_string(std::int64_t(L::kMaxTableCacheMb)) + "] (MB)");
  const std::int64_t lag = p.get_int("max_lag", o.max_lag);
  if (lag < 0 || lag > 1000000) p.fail("max_lag", "must be 0..1000000 (steps)");
  o.max_lag = int(lag);
  o.hold_laggards = p.get_bool("hold_laggards", o.hold_laggards);
  o.plan_around_held = p.get_bool("plan_around_held", o.plan_around_held);
  o.replan_after_delay = p.get_bool("replan_after_delay", o.replan_after_delay);
  (void)p.get_string("problem", "");  // read by lifelong_default_problem()
  steps = p.get_int("steps", steps);
  if (steps < 1 || steps > L::kMaxSteps)
    p.fail("steps", "must be in [1, " + std::to_string(L::kMaxSteps) + "]");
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

// The config's text; a folder is a ConfigError saying so, and every other
// refusal is the input rule's (taut/io/input_file.hpp).
std::string read_config(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(Code::ConfigError, path + ": is a directory, not a lifelong config");
  return read_input_file(path, Code::ConfigError);
}

}  // namespace

std::string lifelong_default_problem(const std::string& path) {
  const std::string text = read_config(path);
  toml::table doc;
  try {
    doc = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw Error(Code::ConfigError, toml_position(e.source(), path) + ": " + std::string(e.description()));
  }
  const toml::node* node = doc["runner"]["problem"].node();
  if (!node) return {};
  const auto problem = node->value_exact<std::string>();
  if (!problem)
    throw Error(Code::ConfigError, toml_position(node->source(), path) +
                                       ": runner.problem: must be a string (a LoRR problem JSON)");
  if (problem->empty()) return {};
  const std::filesystem::path p(*problem);
  return p.is_absolute() ? *problem : (std::filesystem::path(path).parent_path() / p).lexically_normal().string();
}

LifelongConfig load_lifelong_config(const std::string& path, Registry& registry,
                                    const std::vector<ConfigOverride>& overrides) {
  const std::string text = read_config(path);
  // The stages first: this also scans the plugin folders.
  LifelongConfig c{path, {}, 1000, Pipeline::from_string(text, path, registry, kTables), {}, {}, {}};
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
  c.source_type = (*doc)["tasks"]["type"].value_or(std::string());
  c.source = make_plugin<TaskSource>(make_params(doc, *(*doc)["tasks"].as_table(), "tasks", path), "tasks", registry);
  c.assigner =
      make_plugin<TaskAssigner>(make_params(doc, *(*doc)["assigner"].as_table(), "assigner", path), "assigner", registry);
  return c;
}

}  // namespace taut
