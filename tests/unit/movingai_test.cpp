// MovingAI map and scenario readers and the map writer.
#include "taut/io/movingai.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/io_helpers.hpp"
#include "taut/core/status.hpp"

namespace fs = std::filesystem;
using namespace taut;
using namespace taut::test_support;

namespace {

const std::string kFixtures = "tests/fixtures/io/";




std::string map_error(const std::string& text) {
  return input_error([&] { parse_movingai_map(text, "dir/bad.map"); });
}

std::string scen_error(const std::string& text) {
  return input_error([&] { parse_scenario(text, "dir/bad.scen"); });
}

const std::string kHeader53 = "type octile\nheight 3\nwidth 5\nmap\n";

}  // namespace

TEST(MovingAiMap, NonSquareMapIsNotTransposed) {
  const Grid g = read_movingai_map(kFixtures + "five_by_three.map");
  EXPECT_EQ(g.width(), 5);
  EXPECT_EQ(g.height(), 3);
  EXPECT_EQ(g.name, "five_by_three.map");
  // Rows as written in the file: row y, column x.
  const std::string rows[] = {".@..T", "..G@.", "@...W"};
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      const char c = rows[y][x];
      EXPECT_EQ(g.free(x, y), c == '.' || c == 'G') << "x=" << x << " y=" << y;
    }
  EXPECT_TRUE(g.blocked(1, 0));
  EXPECT_TRUE(g.free(4, 1));  // (1, 4) would be off the map
  EXPECT_TRUE(g.blocked(0, 2));
  EXPECT_EQ(g.free_count(), 10u);
}

TEST(MovingAiMap, LeagueOfRobotRunnersCellsAreFree) {
  const Grid g = read_movingai_map(kFixtures + "lorr_small.map");
  ASSERT_EQ(g.width(), 6);
  ASSERT_EQ(g.height(), 4);
  EXPECT_TRUE(g.free(2, 0));   // E
  EXPECT_TRUE(g.free(4, 0));   // S
  EXPECT_TRUE(g.free(0, 1));   // E
  EXPECT_TRUE(g.free(0, 3));   // S
  EXPECT_TRUE(g.blocked(0, 0));  // @
  EXPECT_TRUE(g.blocked(5, 1));  // T
  EXPECT_TRUE(g.blocked(2, 2));  // @
  EXPECT_EQ(g.free_count(), 24u - 6u);
}

TEST(MovingAiMap, OtherTerrainIsBlocked) {
  const Grid g = parse_movingai_map("type octile\nheight 1\nwidth 9\nmap\n.G@OTW?S#\n", "t.map");
  const bool expected[] = {true, true, false, false, false, false, false, true, false};
  for (int x = 0; x < 9; ++x) EXPECT_EQ(g.free(x, 0), expected[x]) << x;
}

TEST(MovingAiMap, CrlfAndMissingFinalNewline) {
  TempDir dir("taut_movingai");
  const std::string lf = slurp(kFixtures + "five_by_three.map");
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Grid ref = parse_movingai_map(lf, "ref.map");
  for (const std::string& text :
       {crlf, crlf.substr(0, crlf.size() - 2), lf.substr(0, lf.size() - 1), lf + "\n\n", crlf + "\r\n  \r\n"}) {
    const Grid g = read_movingai_map(dir.write("m.map", text));
    ASSERT_EQ(g.width(), 5);
    ASSERT_EQ(g.height(), 3);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 5; ++x) EXPECT_EQ(g.free(x, y), ref.free(x, y));
  }
}

TEST(MovingAiMap, RoundTrip) {
  TempDir dir("taut_movingai");
  for (const std::string path : {kFixtures + "five_by_three.map", std::string("maps/warehouse-20-40-10-2-1.map")}) {
    const Grid a = read_movingai_map(path);
    const std::string out = dir.file("copy.map");
    write_movingai_map(a, out);
    const Grid b = read_movingai_map(out);
    EXPECT_EQ(b.name, "copy.map");
    ASSERT_EQ(b.width(), a.width());
    ASSERT_EQ(b.height(), a.height());
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x) ASSERT_EQ(a.free(x, y), b.free(x, y)) << path << " " << x << "," << y;
  }
  const Grid w = read_movingai_map("maps/warehouse-20-40-10-2-1.map");
  EXPECT_EQ(w.width(), 321);
  EXPECT_EQ(w.height(), 123);
}

TEST(MovingAiMap, MissingFile) {
  const std::string msg = input_error([] { read_movingai_map("no/such/file.map"); });
  EXPECT_NE(msg.find("no/such/file.map: cannot open"), std::string::npos) << msg;
}

TEST(MovingAiMap, HeaderErrorsNameTheLine) {
  struct Case {
    std::string text;
    std::string where;
    std::string what;
  };
  const Case cases[] = {
      {"", "dir/bad.map:1:", "type octile"},
      {"type octal\nheight 3\nwidth 5\nmap\n", "dir/bad.map:1:", "type octile"},
      {"Type octile\nheight 3\nwidth 5\nmap\n", "dir/bad.map:1:", "type octile"},
      {"type octile\n", "dir/bad.map:2:", "file ends"},
      {"type octile\nwidth 5\nheight 3\nmap\n", "dir/bad.map:2:", "height"},
      {"type octile\nHEIGHT 3\nwidth 5\nmap\n", "dir/bad.map:2:", "height"},
      {"type octile\nheight 0\nwidth 5\nmap\n", "dir/bad.map:2:", "positive"},
      {"type octile\nheight -3\nwidth 5\nmap\n", "dir/bad.map:2:", "positive"},
      {"type octile\nheight abc\nwidth 5\nmap\n", "dir/bad.map:2:", "not a number"},
      {"type octile\nheight 3\nwidth 5x\nmap\n", "dir/bad.map:3:", "not a number"},
      {"type octile\nheight 3\nwidth\nmap\n", "dir/bad.map:3:", "width"},
      {"type octile\nheight 3\nwidth 99999999999999999999\nmap\n", "dir/bad.map:3:", "width"},
      {"type octile\nheight 3\nwidth 5\n.@..T\n..G@.\n@...W\n", "dir/bad.map:4:", "'map'"},
  };
  for (const Case& c : cases) {
    const std::string msg = map_error(c.text);
    EXPECT_EQ(msg.rfind(c.where, 0), 0u) << c.text << " -> " << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << c.text << " -> " << msg;
  }
}

TEST(MovingAiMap, TruncatedFileNamesTheMissingRowsLine) {
  for (const std::string& tail : {std::string(""), std::string("\n\n"), std::string("\r\n")}) {
    const std::string msg = map_error(kHeader53 + ".@..T\n..G@." + tail);
    EXPECT_EQ(msg.rfind("dir/bad.map:7:", 0), 0u) << msg;
    EXPECT_NE(msg.find("row 3 of 3"), std::string::npos) << msg;
  }
  EXPECT_EQ(map_error(kHeader53).rfind("dir/bad.map:5:", 0), 0u);
}

TEST(MovingAiMap, RowOfWrongWidth) {
  std::string msg = map_error(kHeader53 + ".@..T\n..G@\n@...W\n");
  EXPECT_EQ(msg.rfind("dir/bad.map:6:", 0), 0u) << msg;
  EXPECT_NE(msg.find("has 4 characters"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected width 5"), std::string::npos) << msg;

  msg = map_error(kHeader53 + ".@..T\n..G@.\n@...WW\n");
  EXPECT_EQ(msg.rfind("dir/bad.map:7:", 0), 0u) << msg;
  EXPECT_NE(msg.find("has 6 characters"), std::string::npos) << msg;

  // A blank line inside the rows is a row of width 0.
  msg = map_error(kHeader53 + ".@..T\n\n@...W\n");
  EXPECT_EQ(msg.rfind("dir/bad.map:6:", 0), 0u) << msg;
}

TEST(MovingAiMap, TooManyRows) {
  std::string msg = map_error(kHeader53 + ".@..T\n..G@.\n@...W\n.....\n");
  EXPECT_EQ(msg.rfind("dir/bad.map:8:", 0), 0u) << msg;
  msg = map_error(kHeader53 + ".@..T\n..G@.\n@...W\n\n.....\n\n");
  EXPECT_EQ(msg.rfind("dir/bad.map:9:", 0), 0u) << msg;
}

TEST(Scenario, ReadsFields) {
  const Scenario s = read_scenario(kFixtures + "five_by_three.scen");
  EXPECT_EQ(s.path, kFixtures + "five_by_three.scen");
  ASSERT_EQ(s.entries.size(), 3u);
  const ScenarioEntry& e = s.entries[1];
  EXPECT_EQ(e.bucket, 1);
  EXPECT_EQ(e.map, "five_by_three.map");
  EXPECT_EQ(e.width, 5);
  EXPECT_EQ(e.height, 3);
  EXPECT_EQ(e.start, (Cell{2, 1}));
  EXPECT_EQ(e.goal, (Cell{3, 0}));
  EXPECT_DOUBLE_EQ(e.optimal_length, 1.41421356);
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(s.entries[0].line, 2);
}

TEST(Scenario, Berlin) {
  const Scenario s = read_scenario("maps/Berlin_1_256-random-20.scen");
  ASSERT_EQ(s.entries.size(), 1000u);
  EXPECT_EQ(s.entries[0].map, "Berlin_1_256.map");
  EXPECT_EQ(s.entries[0].start, (Cell{35, 43}));
  EXPECT_EQ(s.entries[0].goal, (Cell{69, 10}));
  EXPECT_DOUBLE_EQ(s.entries[0].optimal_length, 51.76955261);
  EXPECT_EQ(s.entries[999].line, 1001);
}

TEST(Scenario, AcceptsVersionOneDotZeroSpacesAndCrlf) {
  const Scenario a = parse_scenario("version 1.0\r\n3 m.map 5 3 1 2 0 1 1.5\r\n\r\n", "a.scen");
  ASSERT_EQ(a.entries.size(), 1u);
  EXPECT_EQ(a.entries[0].bucket, 3);
  EXPECT_EQ(a.entries[0].start, (Cell{1, 2}));
  EXPECT_EQ(a.entries[0].goal, (Cell{0, 1}));
  EXPECT_DOUBLE_EQ(a.entries[0].optimal_length, 1.5);
  // Tabs keep a map name with a space in one field; no final newline.
  const Scenario b = parse_scenario("version 1\n0\tmy map.map\t5\t3\t1\t2\t0\t1\t1", "b.scen");
  ASSERT_EQ(b.entries.size(), 1u);
  EXPECT_EQ(b.entries[0].map, "my map.map");
}

TEST(Scenario, ErrorsNameFileAndLine) {
  struct Case {
    std::string text;
    std::string where;
    std::string what;
  };
  const std::string ok = "0\tm.map\t5\t3\t1\t2\t0\t1\t1.5\n";
  const Case cases[] = {
      {"", "dir/bad.scen:1:", "version 1"},
      {ok, "dir/bad.scen:1:", "version 1"},
      {"version 2\n" + ok, "dir/bad.scen:1:", "version 1"},
      {"version 1\n" + ok + "0\tm.map\t5\t3\t1\t2\t0\t1\n", "dir/bad.scen:3:", "got 8"},
      {"version 1\n" + ok + ok + "0\tm.map\t5\t3\t1\t2\t0\t1\t1\t9\n", "dir/bad.scen:4:", "got 10"},
      {"version 1\n0\tm.map\t5\tthree\t1\t2\t0\t1\t1.5\n", "dir/bad.scen:2:", "height 'three'"},
      {"version 1\n" + ok + "0\tm.map\t5\t3\t1.5\t2\t0\t1\t1.5\n", "dir/bad.scen:3:", "start_x"},
      {"version 1\n" + ok + "0\tm.map\t5\t3\t1\t2\t0\t1\tfar\n", "dir/bad.scen:3:", "optimal_length"},
  };
  for (const Case& c : cases) {
    const std::string msg = scen_error(c.text);
    EXPECT_EQ(msg.rfind(c.where, 0), 0u) << c.text << " -> " << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << c.text << " -> " << msg;
  }
  const std::string missing = input_error([] { read_scenario("no/such.scen"); });
  EXPECT_NE(missing.find("no/such.scen: cannot open"), std::string::npos) << missing;
}
