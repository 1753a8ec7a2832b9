#include "lorr_2026.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "text_file.hpp"

namespace taut::io_detail {

namespace {

// Line (1-based) of the first `"key"` at or after `from` in the text, else of `from`.
int line_of(const std::string& text, const std::string& key, std::size_t from = 0) {
  std::size_t at = text.find("\"" + key + "\"", from);
  if (at == std::string::npos) at = std::min(from, text.size());
  return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
}

class Fields {
 public:
  Fields(const nlohmann::json& object, const std::string& text, const std::string& path, std::size_t from)
      : o_(object), text_(text), path_(path), from_(from) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw input_error(path_, line_of(text_, key, from_), what);
  }
  bool has(const char* key) const { return o_.contains(key); }
  double number(const char* key, double lo, double hi) const {
    const nlohmann::json& v = o_.at(key);
    if (!v.is_number()) fail(key, std::string("field \"") + key + "\" must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(key, std::string("field \"") + key + "\" must be in [" + shown(lo) + ", " + shown(hi) + "], got " +
                    v.dump());
    return x;
  }
  long long integer(const char* key, long long lo, long long hi) const {
    const nlohmann::json& v = o_.at(key);
    if (!v.is_number_integer()) fail(key, std::string("field \"") + key + "\" must be an integer");
    // Full width first: an unsigned value beyond int64 is out of range, not wrapped.
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(hi))
      fail(key, std::string("field \"") + key + "\" must be at most " + std::to_string(hi) + ", got " + v.dump());
    const long long x = v.get<long long>();
    if (x < lo || x > hi)
      fail(key, std::string("field \"") + key + "\" must be in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "], got " + v.dump());
    return x;
  }
  std::string word(const char* key, std::initializer_list<const char*> allowed) const {
    const nlohmann::json& v = o_.at(key);
    std::string list;
    for (const char* a : allowed) list += std::string(list.empty() ? "" : " or ") + "\"" + a + "\"";
    if (!v.is_string()) fail(key, std::string("field \"") + key + "\" must be " + list);
    const std::string s = v.get<std::string>();
    for (const char* a : allowed)
      if (s == a) return s;
    fail(key, std::string("field \"") + key + "\" must be " + list + ", got \"" + s + "\"");
  }

 private:
  static std::string shown(double x) {
    if (x == std::numeric_limits<double>::max()) return "inf";
    std::string s = std::to_string(x);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  const nlohmann::json& o_;
  const std::string& text_;
  const std::string& path_;
  std::size_t from_;
};

template <std::size_t N>
bool known_key(const char* const (&known)[N], const std::string& key) {
  return std::find_if(std::begin(known), std::end(known), [&](const char* k) { return key == k; }) !=
         std::end(known);
}

LorrDelayConfig read_delay_config(const nlohmann::json& d, const std::string& text, const std::string& path) {
  const std::size_t from = text.find("\"delayConfig\"");
  const Fields f(d, text, path, from == std::string::npos ? 0 : from);
  if (!d.is_object()) f.fail("delayConfig", "field \"delayConfig\" must be an object");
  static const char* const known[] = {"seed",    "minDelay",      "maxDelay",       "eventModel",
                                      "pDelay",  "durationModel", "gaussMeanRatio", "gaussStdRatio"};
  for (const auto& item : d.items())
    if (!known_key(known, item.key())) f.fail(item.key(), "delayConfig: unknown field \"" + item.key() + "\"");
  for (const char* key : {"minDelay", "maxDelay", "eventModel", "pDelay"})
    if (!f.has(key)) f.fail("delayConfig", std::string("delayConfig: missing field \"") + key + "\"");
  LorrDelayConfig c;
  const long long int_max = std::numeric_limits<int>::max();
  if (f.has("seed")) c.seed = std::uint64_t(f.integer("seed", 0, std::numeric_limits<long long>::max()));
  c.min_delay = int(f.integer("minDelay", 1, int_max));
  c.max_delay = int(f.integer("maxDelay", 1, int_max));
  if (c.min_delay > c.max_delay)
    f.fail("maxDelay", "delayConfig: minDelay " + std::to_string(c.min_delay) + " is more than maxDelay " +
                           std::to_string(c.max_delay));
  c.events = f.word("eventModel", {"bernoulli", "poisson"}) == "poisson" ? LorrDelayConfig::Events::Poisson
                                                                          : LorrDelayConfig::Events::Bernoulli;
  c.p_delay = f.number("pDelay", 0.0, 1.0);
  if (f.has("durationModel"))
    c.durations = f.word("durationModel", {"uniform", "gaussian"}) == "gaussian"
                      ? LorrDelayConfig::Durations::Gaussian
                      : LorrDelayConfig::Durations::Uniform;
  if (f.has("gaussMeanRatio")) c.gauss_mean_ratio = f.number("gaussMeanRatio", 0.0, 1.0);
  if (f.has("gaussStdRatio"))
    c.gauss_std_ratio = f.number("gaussStdRatio", 0.0, std::numeric_limits<double>::max());
  return c;
}

}  // namespace

void read_lorr_2026_fields(const nlohmann::json& j, const std::string& text, const std::string& path,
                           LorrProblem& p) {
  const Fields f(j, text, path, 0);
  static const char* const known[] = {"mapFile",     "agentFile", "taskFile",     "teamSize",  "numTasksReveal",
                                      "delayConfig", "agentSize", "agentCounter", "version"};
  for (const auto& item : j.items())
    if (const std::string& key = item.key(); !known_key(known, key))
      p.notes.push_back(path + ":" + std::to_string(line_of(text, key)) + ": unknown field \"" + key +
                        "\" ignored (taut reads the 2024 and 2026 formats)");
  if (f.has("version")) {
    if (!j.at("version").is_string()) f.fail("version", "field \"version\" must be a string");
    p.version = j.at("version").get<std::string>();
  }
  if (f.has("agentSize")) {
    p.agent_size = f.number("agentSize", 0.0, std::numeric_limits<double>::max());
    if (!(p.agent_size > 0.0)) f.fail("agentSize", "field \"agentSize\" must be more than 0");
    if (p.agent_size > 1.0)
      f.fail("agentSize", "agentSize " + j.at("agentSize").dump() +
                              ": taut's robots fit inside one cell (a safety square of side at most 1)");
    p.notes.push_back(path + ": agentSize " + j.at("agentSize").dump() +
                      ": taut plans each robot as a disk of the pipeline's radius inside its cell");
  }
  // The format's default is 10 ticks per action; a 2024 problem has no ticks.
  p.agent_counter = f.has("agentCounter") ? int(f.integer("agentCounter", 1, 1000000))
                    : f.has("delayConfig") ? 10
                                           : 1;
  if (f.has("delayConfig")) {
    p.delays = read_delay_config(j.at("delayConfig"), text, path);
    if (p.agent_counter > 1)
      p.notes.push_back(path + ": agentCounter " + std::to_string(p.agent_counter) +
                        ": a taut step is one action, so delays are sampled " +
                        std::to_string(p.agent_counter) + " times a step and held ceil(ticks / " +
                        std::to_string(p.agent_counter) + ") steps");
  }
}

}  // namespace taut::io_detail
