// The built-in task sources take a run's values from TaskSourceContext
// (taut run --rate, --errands, --tasks FILE, a LoRR problem's task file and
// numTasksReveal) instead of keys written into their config, within the same
// bounds as the keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "taut/core/grid.hpp"
#include "taut/plugin/task_source.hpp"
#include "taut/runtime/registry.hpp"

namespace taut {
namespace {

Registry& registry() {
  static Registry r;
  return r;
}

// A 7 x 3 open map (not square).
Grid open_grid() { return Grid(7, 3); }

std::shared_ptr<TaskSource> source(const std::string& type, const std::string& keys) {
  auto s = registry().create<TaskSource>(type);
  const Status st = s->configure(Params::from_toml(keys));
  EXPECT_TRUE(st.ok()) << st.describe();
  return s;
}

TaskSourceContext context(const Grid& g, TaskSourceOverrides o) {
  TaskSourceContext c;
  c.grid = &g;
  c.agents = 4;
  c.seed = 3;
  c.overrides = std::move(o);
  return c;
}

std::vector<Task> released(TaskSource& s, std::int64_t step) {
  std::vector<Task> out;
  EXPECT_TRUE(s.release(step, 0, 0, out).ok());
  return out;
}

TEST(TaskSourceOverrides, RandomTakesRateAndErrandsFromTheContext) {
  const Grid g = open_grid();
  auto plain = source("random", "rate = 1.0\nerrands = 2\n");
  ASSERT_TRUE(plain->start(context(g, {})).ok());
  EXPECT_EQ(released(*plain, 0).size(), 1u);
  auto s = source("random", "rate = 1.0\nerrands = 2\n");
  TaskSourceOverrides o;
  o.rate = 3.0;
  o.errands = 5;
  ASSERT_TRUE(s->start(context(g, o)).ok());
  const std::vector<Task> tasks = released(*s, 0);
  ASSERT_EQ(tasks.size(), 3u);
  for (const Task& t : tasks) EXPECT_EQ(t.errands.size(), 5u);
}

TEST(TaskSourceOverrides, RandomHoldsOverridesToTheKeysBounds) {
  const Grid g = open_grid();
  for (double rate : {1e10, std::numeric_limits<double>::infinity(), std::nan(""), -1.0}) {
    auto s = source("random", "");
    TaskSourceOverrides o;
    o.rate = rate;
    const Status st = s->start(context(g, o));
    EXPECT_EQ(st.code, Code::UsageError) << rate;
    EXPECT_NE(st.message.find("rate"), std::string::npos) << st.message;
  }
  auto s = source("random", "");
  TaskSourceOverrides o;
  o.errands = 100000000;
  EXPECT_EQ(s->start(context(g, o)).code, Code::UsageError);
}

TEST(TaskSourceOverrides, FileSourcesTakeTheirFileFromTheContext) {
  const auto dir = std::filesystem::temp_directory_path() / ("taut_overrides_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string timed = (dir / "timed.txt").string(), lorr = (dir / "t.tasks").string();
  std::ofstream(timed) << "0 6,2\n2 1,0\n";
  std::ofstream(lorr) << "2\n20\n3\n";
  const Grid g = open_grid();
  // No `file` key: the run gives it.
  auto t = source("timed_file", "");
  EXPECT_EQ(t->start(context(g, {})).code, Code::ConfigError);
  TaskSourceOverrides to;
  to.file = timed;
  ASSERT_TRUE(t->start(context(g, to)).ok());
  const std::vector<Task> first = released(*t, 0);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].errands.front(), g.id(6, 2));
  auto l = source("lorr", "reveal = 1.5\n");
  TaskSourceOverrides lo;
  lo.file = lorr;
  lo.reveal = 0.5;  // 0.5 x 4 agents: a pool of 2
  ASSERT_TRUE(l->start(context(g, lo)).ok());
  EXPECT_EQ(released(*l, 0).size(), 2u);
  lo.reveal = 1e9;
  EXPECT_EQ(l->start(context(g, lo)).code, Code::InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace taut
