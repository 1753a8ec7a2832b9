// taut render to SVG and PNG, end to end on a non-square map: the SVG is
// parsed and its markers checked against the plan's coordinates; the PNG is
// decoded and checked pixel by pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "common/io_helpers.hpp"
#include "render/canvas.hpp"
#include "render/picture_layout.hpp"
#include "render/render_test_support.hpp"
#include "taut/io/movingai.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::test_support {
namespace {

const std::string kMap = "tests/fixtures/render/bay-12x7.map";    // 12 wide, 7 high
const std::string kPlan = "tests/fixtures/render/crossing.plan.json";
// Agents 12 and 13 meet head-on: first contact at t = (4 - 0.7) / 2 = 1.65.
constexpr double kContact = 1.65;

struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;  // a <text> element's content
  double num(const std::string& key) const { return std::stod(attrs.at(key)); }
  std::string get(const std::string& key) const {
    auto it = attrs.find(key);
    return it == attrs.end() ? "" : it->second;
  }
};

// A small XML reader for the SVG: every element with its attributes, and a
// check that tags nest properly.
std::vector<Element> parse_svg(const std::string& text) {
  std::vector<Element> out;
  std::vector<std::string> open;
  const std::regex tag(R"(<(/?)([A-Za-z][\w:-]*)((?:\s+[\w:-]+="[^"]*")*)\s*(/?)>)");
  const std::regex attr(R"(([\w:-]+)="([^"]*)\")");
  const std::size_t base = text.find("<svg");
  EXPECT_NE(base, std::string::npos);
  if (base == std::string::npos) return out;
  std::size_t prev_end = base;  // where the previous tag ended
  for (auto it = std::sregex_iterator(text.begin() + base, text.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    const std::size_t at = base + static_cast<std::size_t>(m.position(0));
    const std::string between = text.substr(prev_end, at - prev_end);
    if (!open.empty() && open.back() == "text") {
      out.back().text += between;  // a <text> element's content
    } else {
      EXPECT_EQ(between.find_first_not_of(" \n"), std::string::npos) << "text outside tags: " << between;
    }
    prev_end = at + static_cast<std::size_t>(m.length(0));
    if (m[1] == "/") {
      EXPECT_FALSE(open.empty());
      if (open.empty()) break;
      EXPECT_EQ(open.back(), m[2]);
      open.pop_back();
      continue;
    }
    Element e{m[2], {}, {}};
    const std::string attrs = m[3];
    for (auto a = std::sregex_iterator(attrs.begin(), attrs.end(), attr); a != std::sregex_iterator(); ++a)
      e.attrs[(*a)[1]] = (*a)[2];
    if (m[4] != "/") open.push_back(e.name);
    out.push_back(std::move(e));
  }
  EXPECT_TRUE(open.empty()) << "unclosed <" << (open.empty() ? "" : open.back()) << ">";
  return out;
}

std::vector<Element> with_class(const std::vector<Element>& all, const std::string& cls) {
  std::vector<Element> out;
  for (const Element& e : all)
    if (e.get("class") == cls) out.push_back(e);
  return out;
}

std::vector<std::pair<double, double>> points(const std::string& list) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(list);
  std::string p;
  while (in >> p) out.emplace_back(std::stod(p.substr(0, p.find(','))), std::stod(p.substr(p.find(',') + 1)));
  return out;
}

render::RenderInput fixture_input() {
  return render::load_render_input({kPlan, ""}, render::read_plan_to_draw(kPlan), read_movingai_map(kMap), kMap);
}

std::vector<Element> render_svg(const TempDir& dir, const std::string& plan, const std::string& extra = "") {
  const std::string out = dir.file("plan.svg");
  const CliResult r = taut_cli("render " + plan + " --map " + kMap + " --out " + out + " " + extra);
  EXPECT_EQ(r.code, 0) << r.output;
  return parse_svg(slurp(out));
}

// Conflict rings, as (agent id, cx, cy).
std::vector<std::tuple<int, double, double>> conflict_rings(const std::vector<Element>& svg) {
  std::vector<std::tuple<int, double, double>> out;
  for (const Element& e : with_class(svg, "conflict")) {
    EXPECT_EQ(e.get("stroke"), render::kConflictColor.hex());
    if (e.name == "circle") out.emplace_back(std::stoi(e.get("data-agent")), e.num("cx"), e.num("cy"));
  }
  return out;
}

TEST(RenderSvg, MarksEveryAgentAtThePlansCoordinates) {
  TempDir dir("taut_render_svg");
  const auto svg = render_svg(dir, kPlan);
  ASSERT_FALSE(svg.empty());
  EXPECT_EQ(svg[0].name, "svg");
  // The map's area in plan coordinates: x across (width 12), y down (height 7).
  const auto free = with_class(svg, "free");
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].num("x"), -0.5);
  EXPECT_EQ(free[0].num("y"), -0.5);
  EXPECT_EQ(free[0].num("width"), 12);
  EXPECT_EQ(free[0].num("height"), 7);
  const std::map<int, std::pair<int, int>> starts{{10, {0, 0}}, {11, {10, 6}}, {12, {5, 5}}, {13, {9, 5}}};
  const std::map<int, std::pair<int, int>> goals{{10, {6, 0}}, {11, {10, 6}}, {12, {9, 5}}, {13, {5, 5}}};
  const auto start_marks = with_class(svg, "start");
  ASSERT_EQ(start_marks.size(), 4u);
  for (const Element& e : start_marks) {
    const auto [x, y] = starts.at(std::stoi(e.get("data-agent")));
    EXPECT_DOUBLE_EQ(e.num("cx"), x);
    EXPECT_DOUBLE_EQ(e.num("cy"), y);
    EXPECT_DOUBLE_EQ(e.num("r"), 0.35);
  }
  const auto goal_marks = with_class(svg, "goal");
  ASSERT_EQ(goal_marks.size(), 4u);
  for (const Element& e : goal_marks) {
    const auto [x, y] = goals.at(std::stoi(e.get("data-agent")));
    EXPECT_DOUBLE_EQ(e.num("x") + e.num("width") / 2, x);
    EXPECT_DOUBLE_EQ(e.num("y") + e.num("height") / 2, y);
  }
  for (const Element& e : with_class(svg, "trajectory")) {
    const int id = std::stoi(e.get("data-agent"));
    const auto pts = points(e.get("points"));
    ASSERT_FALSE(pts.empty());
    EXPECT_EQ(pts.front(), (std::pair<double, double>(starts.at(id).first, starts.at(id).second))) << id;
    EXPECT_EQ(pts.back(), (std::pair<double, double>(goals.at(id).first, goals.at(id).second))) << id;
  }
}

TEST(RenderSvg, BlockedCellsAreExactlyTheMapsWalls) {
  TempDir dir("taut_render_svg");
  const auto svg = render_svg(dir, kPlan);
  const auto blocked = with_class(svg, "blocked");
  ASSERT_EQ(blocked.size(), 1u);
  // "M x y h w v1 h -w z" per run of blocked cells in a row.
  std::set<std::pair<int, int>> drawn;
  const std::string d = blocked[0].get("d");
  const std::regex run(R"(M([-\d.]+) ([-\d.]+)h([\d.]+)v1h-[\d.]+z)");
  for (auto it = std::sregex_iterator(d.begin(), d.end(), run); it != std::sregex_iterator(); ++it) {
    const int x = static_cast<int>(std::lround(std::stod((*it)[1]) + 0.5));
    const int y = static_cast<int>(std::lround(std::stod((*it)[2]) + 0.5));
    for (int k = 0; k < std::stoi((*it)[3]); ++k) drawn.insert({x + k, y});
  }
  const Grid grid = read_movingai_map(kMap);
  std::set<std::pair<int, int>> walls;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.blocked(x, y)) walls.insert({x, y});
  EXPECT_EQ(drawn, walls);
  EXPECT_TRUE(walls.count({8, 4}) && !walls.count({4, 8}));  // the fixture is not symmetric
}

TEST(RenderSvg, ValidationConflictsAreRedAtTheAgentsContactPositions) {
  TempDir dir("taut_render_svg");
  const auto rings = conflict_rings(render_svg(dir, kPlan));
  ASSERT_EQ(rings.size(), 2u);
  std::map<int, std::pair<double, double>> at;
  for (const auto& [id, x, y] : rings) at[id] = {x, y};
  ASSERT_TRUE(at.count(12) && at.count(13));
  EXPECT_NEAR(at[12].first, 5 + kContact, 1e-3);  // 12 moves right from (5, 5)
  EXPECT_NEAR(at[13].first, 9 - kContact, 1e-3);  // 13 moves left from (9, 5)
  EXPECT_NEAR(at[12].second, 5, 1e-9);
  EXPECT_NEAR(at[13].second, 5, 1e-9);
}

TEST(RenderSvg, AValidPlanHasNoRed) {
  TempDir dir("taut_render_svg");
  std::string plan = slurp(kPlan);
  // Agent 13 waits at its start until agent 12 has passed... far away: move it to row 1.
  plan.replace(plan.find("[[0,9,5],[4,5,5]]"), 17, "[[0,9,1],[4,5,1]]");
  plan.replace(plan.find("\"start\":[9,5],\"goal\":[5,5]"), 26, "\"start\":[9,1],\"goal\":[5,1]");
  const auto svg = render_svg(dir, dir.write("valid.json", plan));
  EXPECT_TRUE(conflict_rings(svg).empty());
  EXPECT_TRUE(with_class(svg, "conflict").empty());
}

TEST(RenderSvg, ConflictsListedInThePlanAreTheOnesDrawn) {
  TempDir dir("taut_render_svg");
  std::string plan = slurp(kPlan);
  const std::string listed =
      "\"conflicts\": [{\"agents\": [10, 11], \"first_contact\": 1.0, \"depth\": 0.1}],\n  \"stats\"";
  plan.replace(plan.find("\"stats\""), 7, listed);
  const std::string out = dir.file("listed.svg");
  const CliResult r = taut_cli("render " + dir.write("listed.json", plan) + " --map " + kMap + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "listed in the plan")) << r.output;
  std::map<int, std::pair<double, double>> at;
  for (const auto& [id, x, y] : conflict_rings(parse_svg(slurp(out)))) at[id] = {x, y};
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(at[10], (std::pair<double, double>(1.0, 0.0)));  // agent 10 at t = 1
  EXPECT_EQ(at[11], (std::pair<double, double>(10.0, 6.0)));
}

TEST(RenderSvg, RawGridPathsAreOverlaidDashed) {
  TempDir dir("taut_render_svg");
  // The raw plan as mapf-vis text: agent 10 goes right through (1,1) and back up.
  const std::string raw = dir.write("raw.txt",
                                    "0:(0,0),(10,6),(5,5),(9,5),\n1:(1,1),(10,6),(6,5),(8,5),\n"
                                    "2:(2,0),(10,6),(7,5),(7,4),\n");
  const auto svg = render_svg(dir, kPlan, "--raw " + raw);
  const auto lines = with_class(svg, "raw");
  ASSERT_EQ(lines.size(), 4u);
  for (const Element& e : lines) {
    EXPECT_FALSE(e.get("stroke-dasharray").empty());
    if (e.get("data-agent") == "10")
      EXPECT_EQ(points(e.get("points")), (std::vector<std::pair<double, double>>{{0, 0}, {1, 1}, {2, 0}}));
    if (e.get("data-agent") == "13")
      EXPECT_EQ(points(e.get("points")), (std::vector<std::pair<double, double>>{{9, 5}, {8, 5}, {7, 4}}));
  }
}

TEST(RenderCli, BadInputGivesOneLineAndNoFile) {
  TempDir dir("taut_render_cli");
  CliResult r = taut_cli("render " + kPlan + " --map " + kMap + " --out " + dir.file("x.gif"));
  EXPECT_EQ(r.code, 33) << r.output;
  r = taut_cli("render " + kPlan + " --map tests/fixtures/cli/wall-6x4.map --out " + dir.file("x.svg"));
  EXPECT_EQ(r.code, 30) << r.output;
  EXPECT_TRUE(contains(r.output, kPlan)) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  r = taut_cli("render " + kPlan + " --map " + kMap + " --raw " + dir.write("bad.txt", "0:(1,2),(x,3),\n") +
               " --out " + dir.file("x.svg"));
  EXPECT_EQ(r.code, 30) << r.output;
  EXPECT_TRUE(contains(r.output, "bad.txt:1:")) << r.output;
  EXPECT_TRUE(dir.listing() == std::vector<std::string>{"bad.txt"});
}

TEST(RenderPng, PixelsShowAgentsWallsFloorAndConflicts) {
  TempDir dir("taut_render_png");
  const std::string out = dir.file("plan.png");
  const CliResult r = taut_cli("render " + kPlan + " --map " + kMap + " --scale 10 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const Image img = read_png(out);
  const render::PictureLayout layout = render::lay_out(fixture_input(), 10);
  ASSERT_EQ(img.width, layout.width);
  ASSERT_EQ(img.height, layout.height);
  ASSERT_GE(img.width, 120);  // 12 cells across
  ASSERT_GE(img.height, 70);  // 7 cells down
  // Plan x and y to pixel columns and rows.
  const auto px = [&](double v) { return layout.map_x + static_cast<int>(std::floor((v + 0.5) * 10)); };
  const auto py = [&](double v) { return layout.map_y + static_cast<int>(std::floor((v + 0.5) * 10)); };
  // Each agent's start disk, in its own colour (agents are in file order 0..3).
  const std::vector<std::pair<int, int>> starts{{0, 0}, {10, 6}, {5, 5}, {9, 5}};
  for (std::size_t i = 0; i < starts.size(); ++i) {
    EXPECT_TRUE(near(img.at(px(starts[i].first), py(starts[i].second)), render::agent_color(i), 2))
        << "agent " << i;
    EXPECT_TRUE(is_agent_colour(render::agent_color(i)));
  }
  // Walls, and floor nobody passes.
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{2, 2}, {3, 3}, {8, 3}, {8, 4}})
    EXPECT_TRUE(near(img.at(px(x), py(y)), render::kBlockedColor, 0)) << x << "," << y;
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{11, 0}, {0, 6}, {4, 3}, {3, 6}})
    EXPECT_TRUE(near(img.at(px(x), py(y)), render::kFreeColor, 0)) << x << "," << y;
  // Red at the conflict (agents 12 and 13 at first contact), none near the others.
  EXPECT_GT(count_near(img, px(5 + kContact - 0.45), py(5), 1, is_red), 0);
  EXPECT_GT(count_near(img, px(9 - kContact + 0.45), py(5), 1, is_red), 0);
  EXPECT_EQ(count_near(img, px(0), py(0), 8, is_red), 0);
  EXPECT_EQ(count_near(img, px(10), py(6), 8, is_red), 0);
}

TEST(RenderCli, APngPastThePixelBoundIsAUsageErrorNamingTheFlag) {
  TempDir dir("taut_render_cli");
  // A 256 x 192 map (not square) with one agent: --scale 120 would be 30720 x 23040+ pixels.
  std::string map = "type octile\nheight 192\nwidth 256\nmap\n";
  for (int y = 0; y < 192; ++y) map += std::string(256, '.') + "\n";
  dir.write("big.map", map);
  PlanFile p;
  p.map = "big.map";
  p.width = 256;
  p.height = 192;
  p.agents = {{0, 0.35}};
  p.starts = {{0, 0}};
  p.goals = {{3, 2}};
  p.trajectories = {Trajectory{{{0, 0, 0}, {3, 3, 2}}}};
  write_plan_file(p, dir.file("big.json"));
  CliResult r = taut_cli("render " + dir.file("big.json") + " --scale 120 --out " + dir.file("big.png"));
  EXPECT_EQ(r.code, 33) << r.output;
  EXPECT_TRUE(contains(r.output, "--scale 120")) << r.output;
  EXPECT_TRUE(contains(r.output, std::to_string(render::kMaxPngPixels))) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("big.png")));
  // The scale it advises fits.
  const std::size_t at = r.output.find("give --scale ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const int fits = std::stoi(r.output.substr(at + 13));
  EXPECT_GT(fits, 1);
  EXPECT_LT(fits, 120);
  r = taut_cli("render " + dir.file("big.json") + " --scale " + std::to_string(fits) + " -q --out " + dir.file("big.png"));
  EXPECT_EQ(r.code, 0) << r.output;
  const Image img = read_png(dir.file("big.png"));
  EXPECT_LE(static_cast<std::int64_t>(img.width) * img.height, render::kMaxPngPixels);
  EXPECT_GE(img.width, 256 * fits);
  // An SVG holds no pixels: any scale in range is drawn.
  EXPECT_EQ(taut_cli("render " + dir.file("big.json") + " --scale 120 -q --out " + dir.file("big.svg")).code, 0);
}

TEST(RenderCli, FromAndToMustBeTimesInsideThePlan) {
  TempDir dir("taut_render_cli");
  const std::string out = " --out " + dir.file("p.html");
  struct Case {
    std::string flags, says;
  };
  // The fixture's plan runs from t = 0 to t = 6.
  for (const Case& c : std::vector<Case>{{"--from nan", "--from nan: is not a number"},
                                         {"--to nan", "--to nan: is not a number"},
                                         {"--from inf", "must be a finite time"},
                                         {"--from 7", "--from 7 is after the plan ends (the plan runs from t = 0 to 6)"},
                                         {"--to -1", "--to -1 is before the plan starts"},
                                         {"--from 20 --to 30", "is after the plan ends"},
                                         {"--from 4 --to 3", "--from 4 must not be after --to 3"}}) {
    const CliResult r = taut_cli("render " + kPlan + " --map " + kMap + " " + c.flags + out);
    EXPECT_EQ(r.code, 33) << c.flags << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.says)) << c.flags << ": " << r.output << "\n  should say: " << c.says;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_TRUE(dir.listing().empty());
  // A window that overlaps the run is drawn, even when it reaches past either end.
  EXPECT_EQ(taut_cli("render " + kPlan + " --map " + kMap + " --from -2 --to 1 -q" + out).code, 0);
  EXPECT_EQ(taut_cli("render " + kPlan + " --map " + kMap + " --from 6 -q" + out).code, 0);
}

TEST(RenderSvg, TitleAndLegendSayWhatThePictureShows) {
  TempDir dir("taut_render_svg");
  const std::string raw = dir.write("raw.txt", "0:(0,0),(10,6),(5,5),(9,5),\n1:(1,1),(10,6),(6,5),(8,5),\n");
  const auto svg = render_svg(dir, kPlan, "--raw " + raw);
  const auto titles = with_class(svg, "title");
  ASSERT_EQ(titles.size(), 1u);
  EXPECT_EQ(titles[0].name, "text");
  EXPECT_EQ(titles[0].text, "bay-12x7.map: 4 agents, t = 0 to 6, 1 conflict");
  EXPECT_LT(titles[0].num("y"), -0.5);  // above the map
  std::vector<std::string> labels;
  for (const Element& e : with_class(svg, "legend")) {
    if (e.name == "text") labels.push_back(e.text);
    // Below the map (rows end at 6.5) and inside the page.
    if (e.name == "text") EXPECT_GT(e.num("y"), 6.5) << e.text;
    if (e.name == "circle") EXPECT_GT(e.num("cy"), 6.5);
  }
  for (const char* label : {"agent at its start", "goal", "trajectory", "raw grid path", "conflict (first contact)",
                            "blocked cell", "one colour per agent"})
    EXPECT_NE(std::find(labels.begin(), labels.end(), label), labels.end()) << label;
  // The legend's conflict mark is red like the conflicts, its wall mark the walls' grey.
  bool red_ring = false, grey_block = false;
  for (const Element& e : with_class(svg, "legend")) {
    red_ring |= e.name == "circle" && e.get("stroke") == render::kConflictColor.hex();
    grey_block |= e.name == "rect" && e.get("fill") == render::kBlockedColor.hex();
  }
  EXPECT_TRUE(red_ring && grey_block);
  // Without --raw the legend has no raw entry; a name with XML specials is escaped.
  std::string plan = slurp(kPlan);
  plan.replace(plan.find("\"bay-12x7.map\""), 14, "\"a<b>&c.map\"");
  const auto plain = render_svg(dir, dir.write("named.json", plan));
  for (const Element& e : with_class(plain, "legend")) EXPECT_NE(e.text, "raw grid path");
  ASSERT_EQ(with_class(plain, "title").size(), 1u);
  EXPECT_EQ(with_class(plain, "title")[0].text.rfind("a&lt;b&gt;&amp;c.map: 4 agents", 0), 0u);
}

TEST(RenderPng, TitleAboveAndLegendBelowTheMap) {
  TempDir dir("taut_render_png");
  const std::string out = dir.file("plan.png");
  ASSERT_EQ(taut_cli("render " + kPlan + " --map " + kMap + " --scale 10 -q --out " + out).code, 0);
  const Image img = read_png(out);
  const render::PictureLayout layout = render::lay_out(fixture_input(), 10);
  ASSERT_EQ(img.width, layout.width);
  ASSERT_GT(layout.map_y, 0);
  const auto dark = [](render::Rgb c) { return c.r < 90 && c.g < 90 && c.b < 90; };
  int title_ink = 0, legend_red = 0, legend_ink = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const bool above = y < layout.map_y, below = y >= layout.map_y + 70;
      title_ink += above && dark(img.at(x, y));
      legend_ink += below && dark(img.at(x, y));
      legend_red += below && is_red(img.at(x, y));
    }
  EXPECT_GT(title_ink, 100) << "no title text above the map";
  EXPECT_GT(legend_ink, 200) << "no legend text below the map";
  EXPECT_GT(legend_red, 10) << "no red conflict mark in the legend";
  // Around the map the page has its own colour; the map's corner cell is floor.
  EXPECT_TRUE(near(img.at(0, img.height - 1), render::kPageColor, 0));
  EXPECT_TRUE(near(img.at(layout.map_x + 115, layout.map_y + 5), render::kFreeColor, 0));  // cell (11, 0)
}

}  // namespace
}  // namespace taut::test_support
