// The HTML viewer in headless Chromium, opened from disk: at a known time
// (URL fragment #t=...) the screenshot shows each agent where the plan puts
// it and nothing where no agent is; conflicts are red at their time; the page
// asks for nothing but itself (host resolution fails, and every request is
// recorded). Skips when Chromium is not installed (TAUT_CHROMIUM names the
// browser to use; set it empty to skip).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/io_helpers.hpp"
#include "render/render_test_support.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::test_support {
namespace {

const std::string kMap = "tests/fixtures/render/bay-12x7.map";
const std::string kPlan = "tests/fixtures/render/crossing.plan.json";
constexpr int kCell = 20;  // #cell=20: 20 px per cell, map corner at the canvas corner

std::string chromium() {
  if (const char* env = std::getenv("TAUT_CHROMIUM")) return env;
  const CliResult r = run("command -v chromium || command -v chromium-headless-shell");
  return r.code == 0 ? r.output.substr(0, r.output.find('\n')) : "";
}

class Viewer : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_ = chromium();
    if (browser_.empty()) GTEST_SKIP() << "chromium is not installed (apt-get install chromium)";
    if (run("python3 --version").code != 0) GTEST_SKIP() << "python3 is not installed";
  }
  // Opens `html` at `fragment`; returns the driver's report and fills `shot`.
  nlohmann::json open(const std::string& html, const std::string& fragment, const std::string& shot) {
    const std::string url = "file://" + std::filesystem::absolute(html).string() + "#" + fragment;
    const CliResult r = run("python3 tests/tools/headless_chromium.py --chromium '" + browser_ + "' --width 480 " +
                      "--height 360 --screenshot '" + shot + "' '" + url + "'");
    EXPECT_EQ(r.code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output.substr(r.output.rfind('{')), nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << r.output;
    return j;
  }
  std::string browser_;
};

int px(double v) { return static_cast<int>(std::floor((v + 0.5) * kCell)); }

TEST_F(Viewer, ScreenshotShowsEachAgentWhereThePlanPutsItAtTheRequestedTime) {
  TempDir dir("taut_viewer");
  const std::string html = dir.file("plan.html");
  const CliResult r = taut_cli("render " + kPlan + " --map " + kMap + " --out " + html + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const PlanFile plan = read_plan_file(kPlan);
  for (double t : {0.0, 3.5}) {
    const std::string shot = dir.file("t" + std::to_string(t) + ".png");
    const auto report = open(html, "t=" + std::to_string(t) + "&cell=20&trail=0", shot);
    ASSERT_EQ(report.value("ready", false), true) << report.dump();
    const Image img = read_png(shot);
    ASSERT_EQ(img.width, 480);
    for (std::size_t i = 0; i < plan.agents.size(); ++i) {
      const Vec2 p = plan.trajectories[i].at(t);
      EXPECT_GT(count_near(img, px(p.x()), px(p.y()), 2, is_agent_colour), 20)
          << "agent " << plan.agents[i].id << " at t=" << t << " should be at (" << p.x() << ", " << p.y() << ")";
    }
    // Agent 10 starts at (0, 0) and leaves it: the cell is empty floor at 3.5.
    const auto floor = [](render::Rgb c) { return near(c, render::kFreeColor, 3); };
    if (t == 3.5) EXPECT_EQ(count_near(img, px(0), px(0), 5, floor), 121) << "nobody at (0, 0) at t=3.5";
    else EXPECT_EQ(count_near(img, px(0), px(0), 2, floor), 0) << "agent 10 at (0, 0) at t=0";
    EXPECT_EQ(count_near(img, px(0), px(6), 8, floor), 289) << "nobody near (0, 6)";
    EXPECT_TRUE(near(img.at(px(2), px(2)), render::kBlockedColor, 3)) << "a wall at (2, 2)";
    EXPECT_TRUE(near(img.at(px(8), px(4)), render::kBlockedColor, 3)) << "a wall at (8, 4)";
    EXPECT_TRUE(near(img.at(px(4), px(2)), render::kFreeColor, 3)) << "floor at (4, 2)";
    EXPECT_EQ(count_near(img, 240, 70, 240, is_red), 0) << "no conflict is on at t=" << t;
  }
}

TEST_F(Viewer, ConflictsAreRedAtTheirTime) {
  TempDir dir("taut_viewer");
  const std::string html = dir.file("plan.html");
  ASSERT_EQ(taut_cli("render " + kPlan + " --map " + kMap + " --out " + html + " -q").code, 0);
  // Agents 12 and 13 first touch at t = 1.65 and overlap most at t = 2, both at (7, 5).
  const std::string shot = dir.file("conflict.png");
  ASSERT_EQ(open(html, "t=2&cell=20&trail=0", shot).value("ready", false), true);
  const Image img = read_png(shot);
  EXPECT_GT(count_near(img, px(7), px(5), 14, is_red), 40);
  EXPECT_EQ(count_near(img, px(0), px(0), 14, is_red), 0);
}

TEST_F(Viewer, GoalsAreOpenSquaresInTheAgentsColour) {
  TempDir dir("taut_viewer");
  const std::string html = dir.file("plan.html");
  ASSERT_EQ(taut_cli("render " + kPlan + " --map " + kMap + " --out " + html + " -q").code, 0);
  const std::string shot = dir.file("goals.png");
  ASSERT_EQ(open(html, "t=0&cell=20&trail=0", shot).value("ready", false), true);
  const Image img = read_png(shot);
  // At t = 0 agent 10 stands at (0, 0); its goal (6, 0) is outlined, its centre left as floor.
  const int r = static_cast<int>(std::lround(0.35 * kCell));
  EXPECT_GT(count_near(img, px(6), px(0), r + 1, is_agent_colour), 4 * r) << "no goal square at (6, 0)";
  EXPECT_TRUE(near(img.at(px(6), px(0)), render::kFreeColor, 3)) << "the goal square is open";
  EXPECT_EQ(count_near(img, px(3), px(0), r, is_agent_colour), 0) << "nothing between start and goal";
}

TEST_F(Viewer, MakesNoNetworkRequest) {
  TempDir dir("taut_viewer");
  const std::string html = dir.file("plan.html");
  ASSERT_EQ(taut_cli("render " + kPlan + " --map " + kMap + " --out " + html + " -q").code, 0);
  const std::string page = slurp(html);
  for (const char* pattern : {"http:", "https:", "fetch(", "XMLHttpRequest", "WebSocket", " src=", " href="})
    EXPECT_FALSE(contains(page, pattern)) << pattern;
  // The driver makes host resolution fail and records every request the page makes.
  const auto report = open(html, "t=1&cell=20", dir.file("shot.png"));
  ASSERT_EQ(report.value("ready", false), true) << report.dump();
  ASSERT_TRUE(report.contains("requests"));
  for (const auto& url : report["requests"])
    EXPECT_EQ(url.get<std::string>().rfind("file://", 0), 0u) << "the page asked for " << url;
  EXPECT_EQ(report["requests"].size(), 1u) << report.dump();
  // It rendered without the network: agent 10 is drawn at (1, 0).
  EXPECT_GT(count_near(read_png(dir.file("shot.png")), px(1), px(0), 2, is_agent_colour), 20);
}

}  // namespace
}  // namespace taut::test_support
