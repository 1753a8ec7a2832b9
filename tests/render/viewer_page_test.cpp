// The viewer page without a browser: the plan packed into it decodes back to
// the plan (positions within the 1/256 quantum), --from/--to keep exactly the
// window, the map travels cell by cell, and the page refers to nothing
// outside itself.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <cstring>

#include "common/io_helpers.hpp"
#include "render/render_input.hpp"
#include "render/viewer_page.hpp"
#include "taut/core/status.hpp"
#include "taut/io/movingai.hpp"

namespace taut::test_support {
namespace {

const std::string kMap = "tests/fixtures/render/bay-12x7.map";
const std::string kPlan = "tests/fixtures/render/crossing.plan.json";

std::string between(const std::string& page, const std::string& open_tag) {
  const std::size_t a = page.find(open_tag);
  EXPECT_NE(a, std::string::npos) << open_tag;
  const std::size_t b = page.find("</script>", a);
  return page.substr(a + open_tag.size(), b - a - open_tag.size());
}

std::string unbase64(const std::string& s) {
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (char c : s) {
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* p = std::strchr(alphabet, c);
    if (c == '=' || !p || !c) continue;
    v = v << 6 | static_cast<unsigned>(p - alphabet);
    if ((bits += 6) >= 8) out += static_cast<char>(v >> (bits -= 8));
  }
  return out;
}

// The page's plan, decoded as the viewer's script decodes it.
struct Packed {
  nlohmann::json meta;
  std::vector<std::int32_t> ints;
  std::string map;
  std::vector<std::vector<Waypoint>> paths;
};

Packed unpack(const std::string& page) {
  Packed p;
  p.meta = nlohmann::json::parse(between(page, "<script id=\"taut-meta\" type=\"application/json\">"));
  const std::string z = unbase64(between(page, "<script id=\"taut-blob\" type=\"application/octet-stream\">"));
  const std::size_t n = p.meta["agents"], total = p.meta["waypoints"];
  const std::size_t cells = static_cast<std::size_t>(p.meta["width"]) * p.meta["height"].get<std::size_t>();
  std::string raw(p.meta["bytes"].get<std::size_t>(), '\0');
  uLongf size = raw.size();
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(z.data()),
                       z.size()),
            Z_OK);
  EXPECT_EQ(size, raw.size());
  const auto* bytes = reinterpret_cast<const unsigned char*>(raw.data());
  p.ints.resize(5 * n);  // counts, ids, radii, goal columns, goal rows
  for (std::size_t k = 0; k < p.ints.size(); ++k) {
    const unsigned char* b = bytes + 4 * k;
    p.ints[k] = static_cast<std::int32_t>(b[0] | b[1] << 8 | b[2] << 16 | static_cast<unsigned>(b[3]) << 24);
  }
  p.map = raw.substr(20 * n, cells);
  std::size_t at = 20 * n + cells;
  const auto varint = [&] {  // zigzag LEB128
    std::uint64_t u = 0;
    for (int shift = 0;; shift += 7) {
      const unsigned char b = bytes[at++];
      u |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if (!(b & 0x80)) break;
    }
    return static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1);
  };
  const double tq = p.meta["tq"], pq = p.meta["pq"], t0 = p.meta["t0"];
  p.paths.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.paths[i].resize(p.ints[i]);
  for (int field = 0; field < 3; ++field)
    for (std::size_t i = 0; i < n; ++i) {
      double v = 0;
      for (Waypoint& w : p.paths[i]) {
        v += static_cast<double>(varint());
        (field == 0 ? w.t : field == 1 ? w.x : w.y) = field == 0 ? t0 + v / tq : v / pq;
      }
    }
  EXPECT_EQ(at, raw.size());
  EXPECT_EQ(total, [&] { std::size_t s = 0; for (auto& w : p.paths) s += w.size(); return s; }());
  return p;
}

render::RenderInput input() {
  return render::load_render_input({kPlan, ""}, render::read_plan_to_draw(kPlan), read_movingai_map(kMap), kMap);
}

TEST(ViewerPage, PackedPlanDecodesToThePlan) {
  const render::RenderInput in = input();
  const Packed p = unpack(render::viewer_html(in, {}));
  EXPECT_EQ(p.meta["width"], 12);
  EXPECT_EQ(p.meta["height"], 7);
  ASSERT_EQ(p.paths.size(), 4u);
  const std::size_t n = 4;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(p.ints[n + i], in.plan.agents[i].id);
    EXPECT_NEAR(p.ints[2 * n + i] / 256.0, in.plan.agents[i].radius, 1.0 / 256);
    EXPECT_EQ(p.ints[3 * n + i], in.plan.goals[i].x) << "agent " << i;  // the goals travel, column and row
    EXPECT_EQ(p.ints[4 * n + i], in.plan.goals[i].y) << "agent " << i;
    Trajectory decoded{p.paths[i]};
    for (double t = -1.0; t <= 7.0; t += 0.125) {
      const Vec2 want = in.plan.trajectories[i].at(t), got = decoded.at(t);
      EXPECT_NEAR(got.x(), want.x(), 0.01) << "agent " << i << " t " << t;
      EXPECT_NEAR(got.y(), want.y(), 0.01) << "agent " << i << " t " << t;
    }
  }
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 12; ++x) EXPECT_EQ(p.map[y * 12 + x] != 0, in.grid.blocked(x, y)) << x << "," << y;
  // The conflict (agents 12 and 13, indices 2 and 3) travels with its time.
  ASSERT_EQ(p.meta["conflicts"].size(), 1u);
  EXPECT_EQ(p.meta["conflicts"][0][0], 2);
  EXPECT_EQ(p.meta["conflicts"][0][1], 3);
  EXPECT_NEAR(p.meta["conflicts"][0][2].get<double>(), 1.65, 1e-6);
}

TEST(ViewerPage, FromToKeepsOnlyTheWindow) {
  const render::RenderInput in = input();
  const Packed p = unpack(render::viewer_html(in, {2.5, 3.0}));
  EXPECT_EQ(p.meta["t0"], 2.5);
  EXPECT_EQ(p.meta["span"], 0.5);
  EXPECT_TRUE(p.meta["conflicts"].empty());  // contact at 1.65 is outside [2.5, 3]
  for (std::size_t i = 0; i < p.paths.size(); ++i) {
    ASSERT_FALSE(p.paths[i].empty());
    EXPECT_GE(p.paths[i].front().t, 2.5 - 1e-9);
    EXPECT_LE(p.paths[i].back().t, 3.0 + 1e-9);
    Trajectory decoded{p.paths[i]};
    for (double t = 2.5; t <= 3.0; t += 0.0625) {
      EXPECT_NEAR(decoded.at(t).x(), in.plan.trajectories[i].at(t).x(), 0.01) << i;
      EXPECT_NEAR(decoded.at(t).y(), in.plan.trajectories[i].at(t).y(), 0.01) << i;
    }
  }
  EXPECT_THROW(render::viewer_html(in, {3.0, 2.0}), Error);
}

TEST(ViewerPage, RefersToNothingOutsideItself) {
  const std::string page = render::viewer_html(input(), {});
  for (const char* pattern : {"http:", "https:", "//cdn", "fetch(", "XMLHttpRequest", "WebSocket", "EventSource",
                              "sendBeacon", "import(", "@import", "url(", " src=", " href=", "<link", "<iframe",
                              "<img", "serviceWorker", "Worker("})
    EXPECT_FALSE(contains(page, pattern)) << pattern;
}

TEST(ViewerPage, AMapNameCannotBreakOutOfTheScript) {
  render::RenderInput in = input();
  in.plan.map = "evil</script><script>alert(1)</script>@TAUT_BLOB@";
  const std::string page = render::viewer_html(in, {});
  std::size_t scripts = 0;
  for (std::size_t at = page.find("</script>"); at != std::string::npos; at = page.find("</script>", at + 1))
    ++scripts;
  EXPECT_EQ(scripts, 3u);  // meta, blob, the viewer
  EXPECT_EQ(unpack(page).meta["map"], in.plan.map);
}

}  // namespace
}  // namespace taut::test_support
