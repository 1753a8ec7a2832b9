// Events files and delay files: what they say, and one line with file:line
// for everything they must not say.
#include "taut/io/floor_events.hpp"

#include <gtest/gtest.h>

#include "common/io_helpers.hpp"

namespace taut {
namespace {

using test_support::TempDir;

TEST(FloorEvents, ReadsBlocksUnblocksAndBreakdowns) {
  TempDir dir("floor_events");
  const Grid grid(9, 4);  // not square: x up to 8, y up to 3
  const auto path = dir.write("e.txt",
                              "# aisle 3 closes for restocking\n"
                              "1000 block 8 1\n"
                              "1000 block 2 0 3 4   # a 3 x 4 rectangle\n"
                              "\n"
                              "3000 unblock 2 0 3 4\n"
                              "12 fail 4\n"
                              "20 fail 0 15\n");
  const auto e = read_floor_events(path, grid, 5);
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(e[0].kind, FloorEvent::Kind::Block);
  EXPECT_EQ(e[0].step, 1000);
  EXPECT_EQ(e[0].x, 8);
  EXPECT_EQ(e[0].y, 1);
  EXPECT_EQ(e[0].w, 1);
  EXPECT_EQ(e[0].h, 1);
  EXPECT_EQ(e[0].line, 2);
  EXPECT_EQ(e[1].w, 3);
  EXPECT_EQ(e[1].h, 4);
  EXPECT_EQ(e[2].kind, FloorEvent::Kind::Unblock);
  EXPECT_EQ(e[3].kind, FloorEvent::Kind::Fail);
  EXPECT_EQ(e[3].agent, 4);
  EXPECT_EQ(e[3].duration, -1);
  EXPECT_EQ(e[4].duration, 15);
  EXPECT_EQ(e[4].line, 7);
}

TEST(FloorEvents, BadLinesNameFileAndLine) {
  TempDir dir("floor_events");
  const Grid grid(9, 4);
  struct Case {
    const char* text;
    const char* says;
  };
  const Case cases[] = {
      {"5 block 9 0\n", "column 9 is out of range [0, 8]"},   // x = width
      {"5 block 0 4\n", "row 4 is out of range [0, 3]"},      // y = height (not the width)
      {"5 block 7 0 3 1\n", "width 3 is out of range [1, 2]"},
      {"5 block 0 0 1 0\n", "height 0 is out of range"},
      {"-1 block 0 0\n", "step -1 is out of range"},
      {"5 close 0 0\n", "unknown event 'close'"},
      {"5 fail 5\n", "agent 5 is out of range [0, 4]"},
      {"5 fail 1 0\n", "duration 0 is out of range"},
      {"5 block 0\n", "block takes X Y or X Y W H"},
      {"x block 0 0\n", "step 'x' is not a whole number"},
      {"99999999999999999999 block 0 0\n", "out of range"},
      {"5 fail 2.5\n", "agent '2.5' is not a whole number"},
      {"5\n", "expected 'STEP block|unblock|fail"},
  };
  for (const Case& c : cases) {
    const auto path = dir.write("bad.txt", std::string("# header\n") + c.text);
    const std::string msg = test_support::input_error([&] { read_floor_events(path, grid, 5); });
    EXPECT_NE(msg.find(path + ":2: "), std::string::npos) << c.text << " -> " << msg;
    EXPECT_NE(msg.find(c.says), std::string::npos) << c.text << " -> " << msg;
  }
}

TEST(DelayFile, ReadsStepAgentDuration) {
  TempDir dir("delay_file");
  const auto path = dir.write("d.txt", "# step agent duration\n3 0 2\n3 1 10\n7 0 1\n");
  const auto d = read_delay_file(path, 2);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[1].step, 3);
  EXPECT_EQ(d[1].agent, 1);
  EXPECT_EQ(d[1].duration, 10);
}

TEST(DelayFile, BadLinesNameFileAndLine) {
  TempDir dir("delay_file");
  for (const char* text : {"3 2 1\n", "3 0 0\n", "-3 0 1\n", "3 0\n", "3 0 1 4\n", "3 a 1\n"}) {
    const auto path = dir.write("d.txt", std::string("1 0 1\n") + text);
    const std::string msg = test_support::input_error([&] { read_delay_file(path, 2); });
    EXPECT_NE(msg.find(path + ":2: "), std::string::npos) << text << " -> " << msg;
  }
}

}  // namespace
}  // namespace taut
