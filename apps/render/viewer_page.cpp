// Packing a plan into the viewer page (see viewer_page.hpp).
#include "render/viewer_page.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "taut/core/status.hpp"

namespace taut::render {

namespace {

constexpr int kTimeQuantum = 256;      // 1/256 time step
constexpr int kPositionQuantum = 256;  // 1/256 cell

std::int32_t quantise(double v, int q) {
  const double s = std::round(v * q);
  if (!(std::abs(s) < 2.0e9)) throw Error(Code::InputError, "render: coordinate or time too large for the viewer");
  return static_cast<std::int32_t>(s);
}

// The trajectory within [from, to]: the position at `from`, the waypoints
// strictly inside, the position at `to`.
std::vector<Waypoint> clip(const Trajectory& traj, double from, double to) {
  std::vector<Waypoint> out;
  if (traj.empty()) return out;
  const auto& w = traj.waypoints;
  const double lo = std::max(from, w.front().t), hi = std::min(to, w.back().t);
  if (lo > hi) {  // the agent stands still over the whole window
    const Vec2 p = traj.at(from);
    out.push_back({std::max(from, std::min(to, w.front().t)), p.x(), p.y()});
    return out;
  }
  const Vec2 a = traj.at(lo);
  out.push_back({lo, a.x(), a.y()});
  for (const Waypoint& p : w)
    if (p.t > lo && p.t < hi) out.push_back(p);
  if (hi > lo) {
    const Vec2 b = traj.at(hi);
    out.push_back({hi, b.x(), b.y()});
  }
  return out;
}

std::string zlib_compress(const std::string& raw) {
  uLongf size = compressBound(raw.size());
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                raw.size(), 6) != Z_OK)
    throw Error(Code::InternalError, "render: zlib compression failed");
  out.resize(size);
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(bytes[k]); };
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    const unsigned v = byte(i) << 16 | (i + 1 < bytes.size() ? byte(i + 1) << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

void put(std::string& out, std::int32_t v) {
  unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                        static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
  out.append(reinterpret_cast<const char*>(b), 4);
}

// Zigzag LEB128: small magnitudes of either sign take one or two bytes.
void put_varint(std::string& out, std::int64_t v) {
  std::uint64_t u = (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
  while (u >= 0x80) {
    out += static_cast<char>((u & 0x7f) | 0x80);
    u >>= 7;
  }
  out += static_cast<char>(u);
}

void replace_once(std::string& text, const std::string& placeholder, const std::string& value) {
  const std::size_t at = text.find(placeholder);
  if (at == std::string::npos) throw Error(Code::InternalError, "viewer template lacks " + placeholder);
  text.replace(at, placeholder.size(), value);
}

}  // namespace

std::string viewer_html(const RenderInput& in, const ViewerOptions& options) {
  const PlanFile& plan = in.plan;
  const std::size_t n = plan.agents.size();
  const TimeSpan span = time_span(plan);
  const double from = options.from.value_or(span.start), to = options.to.value_or(span.end);
  if (!(from <= to)) throw Error(Code::UsageError, "render: --from must not be after --to");

  std::vector<std::vector<Waypoint>> kept(n);
  std::size_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    kept[i] = clip(plan.trajectories[i], from, to);
    // Quantised times must increase: of waypoints within one quantum keep the last.
    std::vector<Waypoint> dedup;
    std::int32_t prev = std::numeric_limits<std::int32_t>::min();
    for (const Waypoint& w : kept[i]) {
      const std::int32_t q = quantise(w.t - from, kTimeQuantum);
      if (q <= prev) dedup.back() = w;
      else dedup.push_back(w);
      prev = std::max(prev, q);
    }
    kept[i] = std::move(dedup);
    total += kept[i].size();
  }

  std::string raw;
  raw.reserve(20 * n + in.grid.size() + 5 * total);
  for (std::size_t i = 0; i < n; ++i) put(raw, static_cast<std::int32_t>(kept[i].size()));
  for (std::size_t i = 0; i < n; ++i) put(raw, plan.agents[i].id);
  for (std::size_t i = 0; i < n; ++i) put(raw, quantise(plan.agents[i].radius, kPositionQuantum));
  for (std::size_t i = 0; i < n; ++i) put(raw, plan.goals[i].x);
  for (std::size_t i = 0; i < n; ++i) put(raw, plan.goals[i].y);
  for (int y = 0; y < in.grid.height(); ++y)
    for (int x = 0; x < in.grid.width(); ++x) raw += static_cast<char>(in.grid.blocked(x, y) ? 1 : 0);
  for (int field = 0; field < 3; ++field)
    for (std::size_t i = 0; i < n; ++i) {
      std::int32_t prev = 0;
      for (const Waypoint& w : kept[i]) {
        const std::int32_t q = field == 0   ? quantise(w.t - from, kTimeQuantum)
                               : field == 1 ? quantise(w.x, kPositionQuantum)
                                            : quantise(w.y, kPositionQuantum);
        put_varint(raw, static_cast<std::int64_t>(q) - prev);
        prev = q;
      }
    }

  nlohmann::json meta;
  meta["format"] = "taut-viewer";
  meta["version"] = 2;
  meta["map"] = plan.map;
  meta["width"] = in.grid.width();
  meta["height"] = in.grid.height();
  meta["agents"] = n;
  meta["waypoints"] = total;
  meta["tq"] = kTimeQuantum;
  meta["pq"] = kPositionQuantum;
  meta["t0"] = from;
  meta["bytes"] = raw.size();
  meta["span"] = to - from;
  nlohmann::json conflicts = nlohmann::json::array();
  for (const ConflictMark& c : in.conflicts)
    if (c.time >= from - 0.5 && c.time <= to + 0.5)
      conflicts.push_back({c.a, c.b, c.time - from, c.deepest - from, c.depth});
  meta["conflicts"] = std::move(conflicts);
  std::string meta_text = meta.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  // Inside <script>: no "</" may end it early.
  for (std::size_t at = meta_text.find("</"); at != std::string::npos; at = meta_text.find("</", at))
    meta_text.replace(at, 2, "<\\/");
  // No placeholder either (a map could be named "@TAUT_BLOB@").
  for (std::size_t at = meta_text.find('@'); at != std::string::npos; at = meta_text.find('@', at))
    meta_text.replace(at, 1, "\\u0040");

  std::string page = kViewerTemplate;
  replace_once(page, "@TAUT_META@", meta_text);
  replace_once(page, "@TAUT_BLOB@", base64(zlib_compress(raw)));
  return page;
}

}  // namespace taut::render
