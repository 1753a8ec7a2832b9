#include "sweep.hpp"

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <toml++/toml.h>

#include "config_locator.hpp"
#include "taut/core/status.hpp"

namespace taut::cli {

namespace fs = std::filesystem;

namespace {

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

std::string relative_to(const std::string& base_dir, const std::string& path) {
  if (fs::path(path).is_absolute() || base_dir.empty()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

class SweepReader {
 public:
  SweepReader(std::string path, std::string data_dir) : path_(std::move(path)), data_(std::move(data_dir)) {
    base_ = fs::path(path_).parent_path().string();
  }

  [[noreturn]] void fail(const toml::source_region& where, const std::string& message) const {
    throw Error(Code::ConfigError, path_ + ":" + std::to_string(where.begin.line) + ":" +
                                       std::to_string(where.begin.column) + ": " + message);
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(Code::ConfigError, path_ + ": " + message);
  }

  const toml::array& array(const toml::table& t, const char* key, bool required) const {
    static const toml::array empty;
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) fail(t.source(), std::string(key) + ": missing (a list)");
      return empty;
    }
    if (!n->is_array()) fail(n->source(), std::string(key) + ": expected a list");
    return *n->as_array();
  }

  std::vector<std::string> strings(const toml::table& t, const char* key, bool required) const {
    std::vector<std::string> out;
    for (const toml::node& e : array(t, key, required)) {
      if (!e.is_string()) fail(e.source(), std::string(key) + ": expected strings");
      out.push_back(e.as_string()->get());
    }
    if (required && out.empty()) fail(t.source(), std::string(key) + ": must not be empty");
    return out;
  }

  template <class Int>
  std::vector<Int> positive_ints(const toml::table& t, const char* key, bool required, bool allow_zero) const {
    std::vector<Int> out;
    for (const toml::node& e : array(t, key, required)) {
      // Checked on the file's full 64-bit value, then converted.
      const auto* v = e.as_integer();
      constexpr auto most = std::numeric_limits<Int>::max();
      const bool fits = v && (std::uint64_t(v->get()) <= std::uint64_t(most) || v->get() < 0);
      if (!v || v->get() < (allow_zero ? 0 : 1) || !fits)
        fail(e.source(), std::string(key) + (allow_zero ? ": expected integers >= 0" : ": expected integers > 0") +
                             " and at most " + std::to_string(most));
      out.push_back(static_cast<Int>(v->get()));
    }
    return out;
  }

  Sweep read() const {
    toml::table doc;
    try {
      doc = toml::parse_file(path_);
    } catch (const toml::parse_error& e) {
      if (!fs::exists(path_)) throw Error(Code::InputError, path_ + ": cannot open the sweep file");
      fail(e.source(), std::string(e.description()));
    }
    const toml::table* s = doc["sweep"].as_table();
    if (!s) fail("missing the [sweep] table");
    static const std::set<std::string> known{"configs", "agents", "seeds", "time_limit", "jobs"};
    for (const auto& [k, v] : *s)
      if (!known.count(std::string(k.str()))) fail(k.source(), "sweep." + std::string(k.str()) + ": unknown key");
    Sweep sweep;
    for (const std::string& c : strings(*s, "configs", true)) sweep.configs.push_back(resolve_config(c, base_));
    sweep.agents = positive_ints<int>(*s, "agents", false, false);
    if (s->contains("seeds")) sweep.seeds = positive_ints<std::uint64_t>(*s, "seeds", true, true);
    if (const toml::node* n = s->get("time_limit")) {
      const std::optional<double> v = n->value<double>();
      if (!v || !(*v > 0.0 && *v <= kMaxRunSeconds))
        fail(n->source(), "sweep.time_limit: expected seconds > 0 and at most " + std::to_string(int(kMaxRunSeconds)));
      sweep.time_limit = *v;
    }
    if (const toml::node* n = s->get("jobs")) {
      const auto* v = n->as_integer();
      if (!v || v->get() < 1 || v->get() > kMaxJobs)
        fail(n->source(), "sweep.jobs: expected an integer >= 1 and at most " + std::to_string(kMaxJobs));
      sweep.jobs = static_cast<int>(v->get());
    }
    const toml::node* insts = doc.get("instances");
    if (!insts || !insts->is_array_of_tables()) fail("missing [[instances]] tables (map, scens)");
    for (const toml::node& n : *insts->as_array()) {
      const toml::table& t = *n.as_table();
      for (const auto& [k, v] : t)
        if (k.str() != "map" && k.str() != "scens" && k.str() != "agents")
          fail(k.source(), "instances." + std::string(k.str()) + ": unknown key");
      SweepInstance inst;
      const std::optional<std::string> map = t["map"].value<std::string>();
      if (!map) fail(t.source(), "instances: map: missing (a .map path)");
      inst.map_path = relative_to(data_, *map);
      for (const std::string& sc : strings(t, "scens", true)) inst.scen_paths.push_back(relative_to(data_, sc));
      inst.agents = positive_ints<int>(t, "agents", false, false);
      if (inst.agents.empty() && sweep.agents.empty())
        fail(t.source(), "instances: agents: missing here and in [sweep]");
      sweep.instances.push_back(std::move(inst));
    }
    return sweep;
  }

 private:
  std::string path_, base_, data_;
};

}  // namespace

std::string RunKey::describe() const {
  return scenario + " " + std::to_string(agents) + " agents " + config + " seed " + std::to_string(seed);
}

SweepConfig resolve_config(const std::string& name_or_path, const std::string& base_dir) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       fs::path(name_or_path).extension() == ".toml";
  const std::string path = is_path ? relative_to(base_dir, name_or_path) : locate_config(name_or_path + ".toml");
  return {stem(path), path};
}

std::vector<Run> Sweep::runs() const {
  std::vector<Run> out;
  std::map<RunKey, std::string> seen;
  for (const SweepInstance& inst : instances)
    for (const std::string& scen : inst.scen_paths)
      for (int n : inst.agents.empty() ? agents : inst.agents)
        for (const SweepConfig& c : configs)
          for (std::uint64_t seed : seeds) {
            Run r{{stem(inst.map_path), stem(scen), n, c.label, seed}, inst.map_path, scen, c.path};
            const std::string what = r.map_path + " " + r.scen_path + " " + r.config_path;
            if (auto [it, fresh] = seen.emplace(r.key, what); !fresh)
              throw Error(Code::UsageError, "bench: two runs share the name '" + r.key.describe() +
                                                "' (" + it->second + " and " + what +
                                                "): give files different names");
            out.push_back(std::move(r));
          }
  return out;
}

Sweep read_sweep_file(const std::string& path, const std::string& data_dir) {
  return SweepReader(path, data_dir).read();
}

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::size_t used = 0;
  try {
    const std::size_t at = text.find('/');
    if (at == std::string::npos) throw std::invalid_argument("no slash");
    s.index = std::stoi(text.substr(0, at), &used);
    if (used != at) throw std::invalid_argument("junk");
    const std::string rest = text.substr(at + 1);
    s.count = std::stoi(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("junk");
    slash = '/';
  } catch (const std::exception&) {
  }
  if (slash != '/' || s.count < 1 || s.index < 0 || s.index >= s.count)
    throw Error(Code::UsageError, "bench: --shard '" + text + "': expected K/N with 0 <= K < N");
  return s;
}

std::vector<Run> select_shard(const std::vector<Run>& runs, const Shard& shard) {
  std::vector<Run> out;
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < runs.size();
       i += static_cast<std::size_t>(shard.count))
    out.push_back(runs[i]);
  return out;
}

}  // namespace taut::cli
