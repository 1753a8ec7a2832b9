// ROS map_server maps: every mode, negate, P5 and P2, maxval other than 255,
// PNG (gray, RGB, RGBA),
// unknown cells, the world frame, and one-line errors. Images are 5 x 3.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <string>
#include <vector>

#include "common/cli_run.hpp"
#include "common/io_helpers.hpp"
#include "taut/io/map_file.hpp"
#include "taut/io/ros_map.hpp"
#include "taut/runtime/pipeline.hpp"

namespace taut {
namespace {

using test_support::contains;
using test_support::TempDir;

// Row 0 (top): 0 (black), 254 (white), 205 (grey), 100, 160; then rows 1, 2.
const std::vector<int> kPixels = {0, 254, 205, 100, 160,  //
                                  254, 254, 0, 254, 50,   //
                                  30, 255, 254, 254, 254};

std::string p5(const std::vector<int>& px, int w, int h, int maxval = 255) {
  std::string s = "P5\n# written by a test\n" + std::to_string(w) + " " + std::to_string(h) + "\n" +
                  std::to_string(maxval) + "\n";
  for (int v : px) {
    if (maxval > 255) s += static_cast<char>(v >> 8);
    s += static_cast<char>(v & 255);
  }
  return s;
}

std::string yaml(const std::string& image, const std::string& mode, int negate, const std::string& extra = "") {
  return "image: " + image + "\n" + (mode.empty() ? "" : "mode: " + mode + "\n") +
         "resolution: 0.05\norigin: [-1.5, 2.25, 0.0]\nnegate: " + std::to_string(negate) +
         "\noccupied_thresh: 0.65\nfree_thresh: 0.196  # comment\n" + extra;
}

// "#" blocked, "." free, "?" unknown (and blocked), "!" unknown and free.
std::string picture(const Grid& g) {
  std::string s;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) s += g.unknown(x, y) ? (g.blocked(x, y) ? '?' : '!') : g.blocked(x, y) ? '#' : '.';
    s += '\n';
  }
  return s;
}

Grid load(const std::string& mode, int negate, UnknownCells unknown = UnknownCells::Blocked) {
  TempDir dir("ros_map");
  dir.write("m.pgm", p5(kPixels, 5, 3));
  return read_ros_map(dir.write("m.yaml", yaml("m.pgm", mode, negate)), unknown);
}

TEST(RosMap, TrinaryIsTheDefaultAndClassifiesAsMapServer) {
  // occ = 1 - v/255: 0 -> 1 (blocked), 254 -> 0.004 (free), 205 -> 0.196 (not below free_thresh: unknown),
  // 100 -> 0.608 (unknown), 160 -> 0.373 (unknown), 50 -> 0.804 (blocked), 30 -> 0.88 (blocked).
  EXPECT_EQ(picture(load("", 0)), "#.???\n..#.#\n#....\n");
  EXPECT_EQ(picture(load("trinary", 0)), "#.???\n..#.#\n#....\n");
}

TEST(RosMap, NegateSwapsBlackAndWhite) {
  // occ = v/255: 0 free, 254 and 255 blocked, 205 -> 0.804 blocked, 100 -> 0.392 unknown, 160 -> 0.627
  // unknown, 50 -> 0.196 (not below: unknown), 30 -> 0.118 free.
  EXPECT_EQ(picture(load("trinary", 1)), ".##??\n##.#?\n.####\n");
}

TEST(RosMap, ScaleTreatsValuesBetweenTheThresholdsAsFree) {
  // Between the thresholds map_server writes 1..99; Nav2's costmap reads those as free.
  EXPECT_EQ(picture(load("scale", 0)), "#....\n..#.#\n#....\n");
  EXPECT_EQ(picture(load("scale", 1)), ".##..\n##.#.\n.####\n");
}

TEST(RosMap, RawReadsPixelsAsPercentages) {
  // round(shade * 255) = v: 0..99 free, 100 blocked, above 100 unknown; negate plays no part.
  EXPECT_EQ(picture(load("raw", 1)), picture(load("raw", 0)));
  EXPECT_EQ(picture(load("raw", 0)), ".??#?\n??.?.\n.????\n");
}

TEST(RosMap, UnknownFreeKeepsTheCellsMarked) {
  EXPECT_EQ(picture(load("trinary", 0, UnknownCells::Free)), "#.!!!\n..#.#\n#....\n");
}

TEST(RosMap, OccupancyThresholdsAreStrict) {
  RosMapInfo info;
  info.occupied_thresh = 0.75;
  info.free_thresh = 0.25;
  EXPECT_EQ(ros_occupancy(0.25, info), -1);  // occ = 0.75: not above occupied_thresh
  EXPECT_EQ(ros_occupancy(0.75, info), -1);  // occ = 0.25: not below free_thresh
  EXPECT_EQ(ros_occupancy(0.0, info), 100);
  EXPECT_EQ(ros_occupancy(1.0, info), 0);
  info.mode = RosMapMode::Scale;
  EXPECT_EQ(ros_occupancy(0.5, info), 50);
  EXPECT_EQ(ros_occupancy(0.25, info), 100);  // occ 0.75: rint(1.0 * 100)
  EXPECT_EQ(ros_occupancy(1.0, info, false), -1);  // scale: a pixel not fully opaque is unknown
  EXPECT_EQ(ros_occupancy(0.0, info, false), -1);
  info.mode = RosMapMode::Raw;
  EXPECT_EQ(ros_occupancy(100.0 / 255, info), 100);
  EXPECT_EQ(ros_occupancy(101.0 / 255, info), -1);
  EXPECT_EQ(ros_occupancy(100.0 / 255, info, false), 100);  // alpha plays no part in raw and trinary
  info.mode = RosMapMode::Trinary;
  EXPECT_EQ(ros_occupancy(0.0, info, false), 100);
}

// A PNG of 8-bit pixels (`channels`: 1 gray, 3 RGB, 4 RGBA), its image data
// in stored (uncompressed) deflate blocks: no compressor needed.
std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string be32(std::uint32_t v) {
  return {char(v >> 24), char(v >> 16 & 255), char(v >> 8 & 255), char(v & 255)};
}

std::string png(const std::vector<int>& px, int w, int h, int channels) {
  std::string raw;
  for (int y = 0; y < h; ++y) {
    raw += '\0';  // filter: none
    for (int i = 0; i < w * channels; ++i) raw += static_cast<char>(px[std::size_t(y * w * channels + i)]);
  }
  std::uint32_t a = 1, b = 0;  // Adler-32
  for (unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  const auto n = static_cast<std::uint16_t>(raw.size());
  std::string z = std::string("\x78\x01\x01", 3) + char(n & 255) + char(n >> 8) + char(~n & 255) + char((~n >> 8) & 255) +
                  raw + be32(b << 16 | a);
  const auto chunk = [](const std::string& kind, const std::string& data) {
    return be32(std::uint32_t(data.size())) + kind + data + be32(crc32(kind + data));
  };
  const char colour = channels == 1 ? 0 : channels == 3 ? 2 : 6;
  return std::string("\x89PNG\r\n\x1a\n", 8) +
         chunk("IHDR", be32(std::uint32_t(w)) + be32(std::uint32_t(h)) + std::string{8, colour, 0, 0, 0}) +
         chunk("IDAT", z) + chunk("IEND", "");
}

Grid load_png(const std::string& image, const std::string& mode, int negate = 0) {
  TempDir dir("ros_map_png");
  dir.write("m.png", image);
  return read_ros_map(dir.write("m.yaml", yaml("m.png", mode, negate)), UnknownCells::Free);
}

// PNG pixels as map_server classifies them: the mean of red, green and
// blue; trinary averages the alpha in, scale counts a transparent pixel
// unknown, raw takes the mean as the value.
TEST(RosMap, PngImagesAreClassifiedAsMapServerDoes) {
  // A gray PNG gives the PGM's grid.
  TempDir dir("ros_map_png_gray");
  dir.write("m.png", png(kPixels, 5, 3, 1));
  const Grid from_png = read_ros_map(dir.write("m.yaml", yaml("m.png", "", 0)));
  EXPECT_EQ(picture(from_png), picture(load("", 0)));
  EXPECT_EQ(from_png.frame.resolution, 0.05);
  // RGB, 3 x 1: (0, 255, 255) mean 170, occ 0.33: unknown; (255, 255, 180) -> 230: free; (60, 0, 0) -> 20: blocked.
  const std::vector<int> rgb = {0, 255, 255, 255, 255, 180, 60, 0, 0};
  EXPECT_EQ(picture(load_png(png(rgb, 3, 1, 3), "")), "!.#\n");
  EXPECT_EQ(picture(load_png(png(rgb, 3, 1, 3), "", 1)), "##.\n");  // occ = mean / 255
  // RGBA, 4 x 1: white opaque, white transparent, black opaque, black transparent.
  const std::vector<int> rgba = {255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 0, 255, 0, 0, 0, 0};
  EXPECT_EQ(picture(load_png(png(rgba, 4, 1, 4), "trinary")), ".!##\n");  // means 255, 191, 64, 0
  EXPECT_EQ(picture(load_png(png(rgba, 4, 1, 4), "scale")), ".!#!\n");
  EXPECT_EQ(picture(load_png(png(rgba, 4, 1, 4), "raw")), "!!..\n");  // means 255 (unknown) and 0 (free): no alpha
}

TEST(RosMap, WorldFrameComesFromOriginAndResolution) {
  const Grid g = load("trinary", 0);
  EXPECT_EQ(g.width(), 5);
  EXPECT_EQ(g.height(), 3);
  EXPECT_EQ(g.name, "m.yaml");
  EXPECT_DOUBLE_EQ(g.frame.resolution, 0.05);
  EXPECT_DOUBLE_EQ(g.frame.origin_x, -1.5);
  EXPECT_DOUBLE_EQ(g.frame.origin_y, 2.25);
  EXPECT_DOUBLE_EQ(g.world_x(0), -1.5 + 0.025);  // centre of column 0
  EXPECT_DOUBLE_EQ(g.world_y(2), 2.25 + 0.025);  // the bottom row touches the origin
}

TEST(RosMap, AsciiP2WithOtherMaxvalAndSixteenBitP5) {
  TempDir dir("ros_map");
  // maxval 15: 0 black, 15 white, 8 -> occ 0.467 unknown.
  dir.write("a.pgm", "P2\n# comment\n5 3\n15\n0 15 8 15 15\n15 15 0 15 15\n15 15 15 15 0\n");
  EXPECT_EQ(picture(read_ros_map(dir.write("a.yaml", yaml("a.pgm", "trinary", 0)))), "#.?..\n..#..\n....#\n");
  std::vector<int> wide(15, 65535);
  wide[0] = 0, wide[7] = 30000;  // occ 0.542: unknown
  dir.write("w.pgm", p5(wide, 5, 3, 65535));
  EXPECT_EQ(picture(read_ros_map(dir.write("w.yaml", yaml("w.pgm", "", 0)))), "#....\n..?..\n.....\n");
}

TEST(RosMap, ReadMapDispatchesOnTheExtension) {
  TempDir dir("ros_map");
  dir.write("m.pgm", p5(kPixels, 5, 3));
  const std::string y = dir.write("m.yaml", yaml("m.pgm", "trinary", 0));
  EXPECT_EQ(picture(read_map(y)), picture(read_ros_map(y)));
  const std::string m = dir.write("m.map", "type octile\nheight 1\nwidth 2\nmap\n.@\n");
  EXPECT_EQ(picture(read_map(m)), ".#\n");
}

std::string error_of(const std::string& yaml_text, const std::string& image = "") {
  TempDir dir("ros_map");
  if (!image.empty()) dir.write("m.pgm", image);
  const std::string path = dir.write("m.yaml", yaml_text);
  try {
    read_ros_map(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::InputError);
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(RosMap, BadInputIsOneLineNamingFileAndLine) {
  const std::string good = p5(kPixels, 5, 3);
  EXPECT_PRED2(contains, error_of("image: m.pgm\nresolution: 0.05\n", good), "m.yaml:1: missing key 'origin'");
  EXPECT_PRED2(contains, error_of(yaml("m.pgm", "fuzzy", 0), good), "m.yaml:2: mode: expected trinary");
  EXPECT_PRED2(contains, error_of(yaml("m.pgm", "", 2), good), "m.yaml:4: negate: expected 0 or 1");
  EXPECT_PRED2(contains, error_of("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.2\n", good),
                       "m.yaml:2: resolution must be positive");
  EXPECT_PRED2(contains, error_of("image: m.pgm\nresolution: 1\norigin: [0, 0, 0.5]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.2\n", good),
                       "m.yaml:3: origin: a rotated map");
  EXPECT_PRED2(contains, error_of("image: m.pgm\nresolution: 1\norigin: [0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.2\n", good),
                       "m.yaml:3: origin: expected [x, y, yaw], got 2 numbers");
  EXPECT_PRED2(contains, error_of("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.2\nfree_thresh: 0.6\n", good),
                       "m.yaml:6: free_thresh must be below occupied_thresh");
  EXPECT_PRED2(contains, error_of(yaml("m.jpg", "", 0)), "m.yaml:1: image 'm.jpg': jpg images are not read");
  EXPECT_PRED2(contains, error_of(yaml("m.pgm", "", 0)), "m.yaml:1: image 'm.pgm': ");
  EXPECT_PRED2(contains, error_of(yaml("m.pgm", "", 0), "\x89PNG\r\n"), "m.pgm:1: not a readable PNG image");
  EXPECT_PRED2(contains, error_of(yaml("m.pgm", "", 0), good.substr(0, good.size() - 1)),
                       "m.pgm:5: the raster is truncated: 5x3 pixels need 15 bytes, the file has 14");
  EXPECT_PRED2(contains, error_of(yaml("m.pgm", "", 0), "P6\n5 3\n255\n"), "m.pgm:1: not a PGM image");
  EXPECT_PRED2(contains, error_of(yaml("m.pgm", "", 0), "P2\n2 1\n10\n3 11\n"), "m.pgm:4: pixel 1 must be in [0, 10]");
  EXPECT_PRED2(contains, error_of(yaml("m.pgm", "", 0), "P2\n2 1\n10\n3"), "m.pgm:4: expected pixel 1, file ends");
}

// The image is read as every input is: a device or a FIFO is refused, naming
// the YAML line and the image, without waiting for a writer.
TEST(RosMap, ImageThatIsNotARegularFileIsRefused) {
  TempDir dir("ros_map_fifo");  // not error_of's folder, which it empties
  const std::string fifo = dir.file("m.pgm");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& image : {std::string("/dev/zero"), fifo}) {
    const std::string what = error_of(yaml(image, "", 0));
    EXPECT_PRED2(contains, what, "m.yaml:1: image '" + image + "': ");
    EXPECT_PRED2(contains, what, "not a regular file");
  }
}

// The built-in graph source reads YAML maps; its `unknown` key says how unknown cells plan.
TEST(RosMap, GraphTableUnknownKey) {
  TempDir dir("ros_map");
  dir.write("m.pgm", p5(kPixels, 5, 3));
  const std::string y = dir.write("m.yaml", yaml("m.pgm", "trinary", 0));
  auto grid_with = [&](const std::string& unknown_line) {
    Registry registry;
    registry.add_search_path(TAUT_PLUGIN_DIR);
    const std::string toml = "[pipeline]\nstages = [\"graph\", \"generator\"]\n[graph]\ntype = \"movingai\"\n"
                             "file = \"" + y + "\"\n" + unknown_line + "[generator]\ntype = \"pibt8\"\n";
    Pipeline p = Pipeline::from_string(toml, "t.toml", registry);
    return picture(p.build_graph({}, p.deadline()));
  };
  EXPECT_EQ(grid_with(""), "#.???\n..#.#\n#....\n");
  EXPECT_EQ(grid_with("unknown = \"free\"\n"), "#.!!!\n..#.#\n#....\n");
  try {
    grid_with("unknown = \"maybe\"\n");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::ConfigError);
    EXPECT_PRED2(contains, std::string(e.what()), "t.toml:6:1: graph.unknown: must be \"blocked\" or \"free\"");
  }
}

// taut plan and taut validate take --map F.yaml; a bad YAML is exit 30 in one line.
TEST(RosMap, PlanAndValidateReadYamlMaps) {
  TempDir dir("ros_map");
  std::vector<int> px(12 * 7, 254);
  for (int y = 1; y < 6; ++y) px[y * 12 + 5] = 0;  // a wall with gaps at the top and bottom rows
  dir.write("room.pgm", p5(px, 12, 7));
  const std::string y = dir.write("room.yaml", yaml("room.pgm", "trinary", 0));
  const std::string plan = dir.file("plan.json");
  const auto r = test_support::run_taut("plan --map '" + y + "' --random 4 --seed 3 -q --out '" + plan + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_PRED2(contains, test_support::slurp(plan), "\"width\": 12");
  const auto v = test_support::run_taut("validate '" + plan + "' --map '" + y + "'");
  EXPECT_EQ(v.code, 0) << v.output;
  // An agent on an unknown (grey) cell: refused unless --unknown free.
  px[0] = 205;
  dir.write("room.pgm", p5(px, 12, 7));
  const std::string scen = dir.write("s.scen", "version 1\n0\troom.yaml\t12\t7\t0\t0\t11\t6\t12\n");
  const std::string flags = "--map '" + y + "' --scen '" + scen + "' --agents 1 -q --out '" + plan + "'";
  const auto blocked = test_support::run_taut("plan " + flags);
  EXPECT_EQ(blocked.code, 30) << blocked.output;
  EXPECT_PRED2(contains, blocked.output, "is on an obstacle");
  const auto freed = test_support::run_taut("plan " + flags + " --unknown free");
  EXPECT_EQ(freed.code, 0) << freed.output;
  // The plan records the grid's hash: with the unknown cells blocked, the map is not the plan's.
  const auto other = test_support::run_taut("validate '" + plan + "' --map '" + y + "'");
  EXPECT_EQ(other.code, 30) << other.output;
  EXPECT_PRED2(contains, other.output, "differs from the one the plan was made on");
  EXPECT_EQ(test_support::run_taut("validate '" + plan + "' --map '" + y + "' --unknown free").code, 0);
  // The map the plan records (the .yaml) is read the same way, and render takes --unknown too.
  EXPECT_EQ(test_support::run_taut("validate '" + plan + "' --unknown free").code, 0);
  const std::string svg = dir.file("plan.svg");
  const auto drawn = test_support::run_taut("render '" + plan + "' --unknown free -q --out '" + svg + "'");
  EXPECT_EQ(drawn.code, 0) << drawn.output;
  EXPECT_PRED2(contains, test_support::slurp(svg), "<svg");
  const auto with_config = test_support::run_taut("validate '" + plan + "' --unknown free --config configs/octomap.toml");
  EXPECT_EQ(with_config.code, 33) << with_config.output;
  const auto both = test_support::run_taut("plan " + flags + " --unknown free --config configs/octomap.toml");
  EXPECT_EQ(both.code, 33) << both.output;
  const std::string bad = dir.write("bad.yaml", "image: room.pgm\nmode: fuzzy\n");
  const auto b = test_support::run_taut("plan --map '" + bad + "' --random 4 -q");
  EXPECT_EQ(b.code, 30) << b.output;
  EXPECT_PRED2(contains, b.output, "bad.yaml:2: mode: expected trinary, scale or raw");
  EXPECT_EQ(std::count(b.output.begin(), b.output.end(), '\n'), 1) << b.output;
}

}  // namespace
}  // namespace taut
