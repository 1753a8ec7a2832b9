#include "taut/plugin/params.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "params_impl.hpp"
#include "taut/core/status.hpp"

namespace taut {

std::string toml_position(const toml::source_region& where, const std::string& fallback_source) {
  std::ostringstream os;
  os << (where.path && !where.path->empty() ? *where.path : fallback_source) << ':'
     << where.begin.line << ':' << where.begin.column;
  return os.str();
}

Params make_params(std::shared_ptr<toml::table> document, const toml::table& table,
                   std::string instance_id, std::string source) {
  auto impl = std::make_shared<ParamsAccess::Impl>();
  impl->document = std::move(document);
  impl->table = &table;
  impl->instance_id = std::move(instance_id);
  impl->source = std::move(source);
  return ParamsAccess::make(std::move(impl));
}

Params::Params() : impl_(std::make_shared<Impl>()) {}
Params::Params(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
Params::~Params() = default;
Params::Params(const Params&) = default;
Params& Params::operator=(const Params&) = default;

Params Params::from_toml(std::string_view text, std::string_view source) {
  auto doc = std::make_shared<toml::table>();
  try {
    *doc = toml::parse(text, std::string(source));
  } catch (const toml::parse_error& e) {
    throw Error(Code::ConfigError,
                toml_position(e.source(), std::string(source)) + ": " + std::string(e.description()));
  }
  return make_params(doc, *doc, "params", std::string(source));
}

const std::string& Params::instance_id() const { return impl_->instance_id; }

namespace {
const toml::node* lookup(const ParamsAccess::Impl& impl, std::string_view key) {
  if (!impl.table) return nullptr;
  impl.read.emplace(key);
  return impl.table->get(key);
}
}  // namespace

bool Params::has(std::string_view key) const { return lookup(*impl_, key) != nullptr; }

double Params::get_double(std::string_view key, double fallback) const {
  const toml::node* n = lookup(*impl_, key);
  if (!n) return fallback;
  if (auto v = n->value_exact<double>()) return *v;
  if (auto v = n->value_exact<std::int64_t>()) return static_cast<double>(*v);
  fail(key, "must be a number");
}

std::int64_t Params::get_int(std::string_view key, std::int64_t fallback) const {
  const toml::node* n = lookup(*impl_, key);
  if (!n) return fallback;
  if (auto v = n->value_exact<std::int64_t>()) return *v;
  fail(key, "must be an integer");
}

namespace {
template <class T>
std::string range_text(T lo, T hi) {
  std::ostringstream os;
  os.precision(17);
  os << "must be in [" << lo << ", " << hi << "]";
  return os.str();
}
}  // namespace

std::int64_t Params::get_int(std::string_view key, std::int64_t fallback, std::int64_t lo, std::int64_t hi,
                             std::string_view message) const {
  const std::int64_t v = get_int(key, fallback);
  if (v < lo || v > hi) fail(key, message.empty() ? range_text(lo, hi) : std::string(message));
  return v;
}

double Params::get_double(std::string_view key, double fallback, double lo, double hi,
                          std::string_view message) const {
  const double v = get_double(key, fallback);
  if (!std::isfinite(v) || v < lo || v > hi)
    fail(key, message.empty() ? range_text(lo, hi) : std::string(message));
  return v;
}

bool Params::get_bool(std::string_view key, bool fallback) const {
  const toml::node* n = lookup(*impl_, key);
  if (!n) return fallback;
  if (auto v = n->value_exact<bool>()) return *v;
  fail(key, "must be true or false");
}

std::string Params::get_string(std::string_view key, std::string fallback) const {
  const toml::node* n = lookup(*impl_, key);
  if (!n) return fallback;
  if (auto v = n->value_exact<std::string>()) return *v;
  fail(key, "must be a string");
}

std::string Params::get_path(std::string_view key, std::string fallback) const {
  const std::string value = get_string(key, std::move(fallback));
  const std::filesystem::path p(value);
  if (value.empty() || p.is_absolute()) return value;
  const std::filesystem::path base = std::filesystem::path(impl_->source).parent_path();
  return base.empty() ? value : (base / p).lexically_normal().string();
}

std::vector<std::string> Params::get_strings(std::string_view key) const {
  const toml::node* n = lookup(*impl_, key);
  std::vector<std::string> out;
  if (!n) return out;
  const toml::array* arr = n->as_array();
  if (!arr) fail(key, "must be an array of strings");
  for (const toml::node& e : *arr) {
    auto v = e.value_exact<std::string>();
    if (!v) fail(key, "must be an array of strings");
    out.push_back(*v);
  }
  return out;
}

std::string Params::where(std::string_view key) const {
  if (!impl_->table) return impl_->source.empty() ? "<params>" : impl_->source;
  if (const toml::node* n = impl_->table->get(key)) {
    // Point at the key itself when toml++ kept it, else at the value.
    auto it = impl_->table->find(key);
    if (it != impl_->table->end() && it->first.source().begin.line > 0)
      return toml_position(it->first.source(), impl_->source);
    return toml_position(n->source(), impl_->source);
  }
  return toml_position(impl_->table->source(), impl_->source);
}

void Params::fail(std::string_view key, std::string_view message) const {
  std::string who = impl_->instance_id.empty() ? std::string(key)
                                               : impl_->instance_id + "." + std::string(key);
  throw Error(Code::ConfigError, where(key) + ": " + who + ": " + std::string(message));
}

std::vector<std::string> Params::unread_keys() const {
  std::vector<std::string> out;
  if (!impl_->table) return out;
  for (const auto& [k, v] : *impl_->table)
    if (!impl_->read.count(k.str())) out.emplace_back(k.str());
  return out;
}

}  // namespace taut
