// taut run end to end: the bundled LoRR problem, random and timed task
// streams, compact and JSON outputs that taut validate accepts, Ctrl-C, and
// every bad input of the lifelong formats: one line naming file:line, exit 30
// (31 for the config), nothing written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <pty.h>
#include <poll.h>
#include <string>
#include "common/cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using taut::test_support::CliRun;

CliRun taut(const std::string& args) { return taut::test_support::run_taut(args); }

class RunCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("taut_run_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string tmp(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(tmp(name)) << text;
    return tmp(name);
  }
  // A LoRR problem on the 14 x 6 rooms map; `field` replaces one line.
  std::string problem(const std::string& agents, const std::string& tasks, const std::string& extra = "") {
    write("a.agents", agents);
    write("t.tasks", tasks);
    return write("p.json", "{\n\"mapFile\": \"" + fs::absolute(kMap).string() +
                               "\",\n\"agentFile\": \"a.agents\",\n\"taskFile\": \"t.tasks\",\n" +
                               (extra.empty() ? "\"teamSize\": 2,\n" : extra) + "\"numTasksReveal\": 1.5\n}\n");
  }
  // One line naming `where`, the code, and no output files.
  void expect_clean_failure(const CliRun& r, int code, const std::string& where) {
    EXPECT_EQ(r.code, code) << r.output;
    EXPECT_NE(r.output.find(where), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(tmp("out.json")));
    EXPECT_FALSE(fs::exists(tmp("steps.csv")));
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  std::string outputs() const { return " --out " + tmp("out.json") + " --csv " + tmp("steps.csv") + " -q"; }
  const std::string kMap = "tests/fixtures/run/rooms-14x6.map";
  fs::path dir_;
};

TEST_F(RunCli, BundledProblemRunsAndValidates) {
  const CliRun r = taut("run --steps 120 --out " + tmp("out.json") + " --csv " + tmp("steps.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tasks finished"), std::string::npos);
  const CliRun v = taut("validate " + tmp("out.json") + " --map maps/random-32-32-20.map");
  EXPECT_EQ(v.code, 0) << v.output;
  std::ifstream csv(tmp("steps.csv"));
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 121);
}

TEST_F(RunCli, CompactOutputValidatesAndAJointGapIsCaught) {
  const CliRun r = taut("run --map maps/warehouse-20-40-10-2-1.map --agents 50 --tasks random --rate 2 "
                        "--errands 3 --steps 80 -q --out " + tmp("run.tpc"));
  ASSERT_EQ(r.code, 0) << r.output;
  const CliRun v = taut("validate " + tmp("run.tpc") + " --map maps/warehouse-20-40-10-2-1.map");
  EXPECT_EQ(v.code, 0) << v.output;
  EXPECT_NE(v.output.find("windows"), std::string::npos) << v.output;
  // Cut the file short: refused as an input error, not reported valid.
  const auto size = fs::file_size(tmp("run.tpc"));
  fs::resize_file(tmp("run.tpc"), size / 2);
  EXPECT_EQ(taut("validate " + tmp("run.tpc") + " --map maps/warehouse-20-40-10-2-1.map").code, 30);
}

TEST_F(RunCli, CompactOutputRendersLikeItsJsonForm) {
  const std::string map = " --map maps/warehouse-20-40-10-2-1.map";
  ASSERT_EQ(taut("run" + map + " --agents 20 --tasks random --rate 1 --steps 40 -q --out " + tmp("run.tpc")).code, 0);
  ASSERT_EQ(taut("run" + map + " --agents 20 --tasks random --rate 1 --steps 40 -q --out " + tmp("run.json")).code, 0);
  ASSERT_EQ(taut("render " + tmp("run.tpc") + map + " --out " + tmp("a.svg")).code, 0);
  ASSERT_EQ(taut("render " + tmp("run.json") + map + " --out " + tmp("b.svg")).code, 0);
  std::ifstream a(tmp("a.svg")), b(tmp("b.svg"));
  const std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_NE(sa.find("class=\"trajectory\""), std::string::npos);
  EXPECT_EQ(sa, sb);  // same seed, same run: the compact file draws exactly as the JSON one
}

TEST_F(RunCli, TimedTaskFileIsServed) {
  const std::string tasks = write("timed.txt", "# step errands\n0 13,0\n7 0,4 7,0\n13 1,2\n");
  const CliRun r = taut("run --map " + kMap + " --agents 3 --tasks " + tasks + " --steps 60 --out " + tmp("out.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tasks finished 3 "), std::string::npos) << r.output;
}

TEST_F(RunCli, CtrlCStopsAtAWindowWritesWhatRanAndExits21) {
  const std::string out = tmp("out.tpc");
  const pid_t pid = fork();
  if (pid == 0) {
    execl(TAUT_CLI, TAUT_CLI, "run", "--map", "maps/Berlin_1_256.map", "--agents", "300", "--tasks", "random",
          "--rate", "5", "--steps", "100000", "-q", "--out", out.c_str(), (char*)nullptr);
    _exit(127);
  }
  // Wait for the first windows (the output's temporary file grows), then interrupt.
  for (int i = 0; i < 600; ++i) {
    bool started = false;
    for (const auto& e : fs::directory_iterator(dir_)) started |= fs::file_size(e.path()) > 20000;
    if (started) break;
    usleep(100000);
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 21);
  EXPECT_EQ(taut("validate " + out + " --map maps/Berlin_1_256.map").code, 0);
}

TEST_F(RunCli, LorrMissingField) {
  write("a.agents", "1\n0\n");
  write("t.tasks", "1\n5\n");
  const std::string p = write("p.json", "{\n\"mapFile\": \"x.map\",\n\"agentFile\": \"a.agents\",\n\"teamSize\": 1,\n"
                                        "\"numTasksReveal\": 1.5\n}\n");
  expect_clean_failure(taut("run --problem " + p + outputs()), 30, "p.json:1: missing field \"taskFile\"");
}

TEST_F(RunCli, LorrWrongType) {
  const std::string p = problem("2\n0\n1\n", "1\n5\n", "\"teamSize\": \"two\",\n");
  expect_clean_failure(taut("run --problem " + p + outputs()), 30, "p.json:5: field \"teamSize\" must be an integer");
}

TEST_F(RunCli, AgentCountDisagreesWithLines) {
  expect_clean_failure(taut("run --problem " + problem("3\n0\n1\n", "1\n5\n") + outputs()), 30,
                       "a.agents:3: the file declares 3 agents but lists 2");
}

TEST_F(RunCli, LocationOutOfRange) {
  expect_clean_failure(taut("run --problem " + problem("2\n0\n84\n", "1\n5\n") + outputs()), 30,
                       "a.agents:3: location 84 is outside the 14x6 map");
}

TEST_F(RunCli, LocationOnObstacle) {
  expect_clean_failure(taut("run --problem " + problem("2\n0\n1\n", "2\n5\n3,16\n") + outputs()), 30,
                       "t.tasks:3: location 16 (column 2, row 1) is on an obstacle");
}

TEST_F(RunCli, TwoAgentsOnOneCell) {
  expect_clean_failure(taut("run --problem " + problem("2\n0\n0\n", "1\n5\n") + outputs()), 30,
                       "a.agents:3: two agents start on location 0 (also line 2)");
}

TEST_F(RunCli, TaskWithNoErrands) {
  expect_clean_failure(taut("run --problem " + problem("2\n0\n1\n", "2\n5\n,\n") + outputs()), 30,
                       "t.tasks:3: an empty location");
  const std::string timed = write("timed.txt", "0 1,0\n4\n");
  expect_clean_failure(taut("run --map " + kMap + " --agents 2 --tasks " + timed + outputs()), 30,
                       "timed.txt:2: a task with no errands");
}

TEST_F(RunCli, EmptyTaskFile) {
  expect_clean_failure(taut("run --problem " + problem("2\n0\n1\n", "") + outputs()), 30,
                       "t.tasks:1: empty file");
  const std::string timed = write("timed.txt", "# nothing\n");
  expect_clean_failure(taut("run --map " + kMap + " --agents 2 --tasks " + timed + outputs()), 30,
                       "timed.txt:1: the task file lists no task");
}

TEST_F(RunCli, NegativeRate) {
  expect_clean_failure(taut("run --map " + kMap + " --agents 2 --tasks random --rate -1" + outputs()), 33,
                       "--rate -1");
  const std::string cfg = write("neg.toml", "[tasks]\ntype = \"random\"\nrate = -2.0\n"
                                            "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
  expect_clean_failure(taut("run --config " + cfg + " --map " + kMap + " --agents 2 --tasks random" + outputs()), 31,
                       "neg.toml:3:");
}

TEST_F(RunCli, NegativeEscapeSteps) {
  const std::string cfg = write("esc.toml", "[runner]\nescape_steps = -1\n[tasks]\ntype = \"random\"\n"
                                            "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
  expect_clean_failure(taut("run --config " + cfg + " --map " + kMap + " --agents 2 --tasks random" + outputs()), 31,
                       "esc.toml:2:");
}

TEST_F(RunCli, ReplanEveryLongerThanWindow) {
  const std::string cfg = write("bad.toml", "[runner]\nwindow = 3\nreplan_every = 4\n[tasks]\ntype = \"random\"\n"
                                            "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
  expect_clean_failure(taut("run --config " + cfg + " --map " + kMap + " --agents 2 --tasks random" + outputs()), 31,
                       "bad.toml:3:");
}

TEST_F(RunCli, LorrTaskLineWithAnEmptyLocation) {
  for (const std::string line : {"5,,6", "5,6,", ",5"})
    expect_clean_failure(taut("run --problem " + problem("2\n0\n1\n", "2\n7\n" + line + "\n") + outputs()), 30,
                         "t.tasks:3: an empty location in '" + line + "'");
}

TEST_F(RunCli, LorrDuplicateKeyIsRefused) {
  const std::string p = problem("2\n0\n1\n", "1\n5\n", "\"teamSize\": 2,\n\"teamSize\": 1,\n");
  expect_clean_failure(taut("run --problem " + p + outputs()), 30, "p.json:6:1: key \"teamSize\" appears twice");
}

TEST_F(RunCli, LorrTeamSizeLargerThanTheAgentsFile) {
  const std::string p = problem("2\n0\n1\n", "1\n5\n", "\"teamSize\": 3,\n");
  expect_clean_failure(taut("run --problem " + p + outputs()), 30,
                       "p.json:5: teamSize 3 but the agents file a.agents lists 2 agents");
}

TEST_F(RunCli, LorrTeamSizeIsCheckedBeforeItIsNarrowed) {
  // 2^32 + 2 would be 2 as a 32-bit int, the agents file's count.
  const std::string p = problem("2\n0\n1\n", "1\n5\n", "\"teamSize\": 4294967298,\n");
  expect_clean_failure(taut("run --problem " + p + outputs()), 30, "p.json:5: teamSize 4294967298 must be in [1, ");
  const std::string q = problem("2\n0\n1\n", "1\n5\n", "\"teamSize\": -4294967294,\n");
  expect_clean_failure(taut("run --problem " + q + outputs()), 30, "p.json:5: teamSize -4294967294 must be in [1, ");
}

TEST_F(RunCli, LorrTasksRevealedAtOnceAreBounded) {
  const std::string p = write("p.json", "{\"mapFile\": \"" + fs::absolute(kMap).string() +
                                            "\", \"agentFile\": \"a.agents\", \"taskFile\": \"t.tasks\",\n"
                                            "\"teamSize\": 2,\n\"numTasksReveal\": 1e7\n}\n");
  write("a.agents", "2\n0\n1\n");
  write("t.tasks", "1\n5\n");
  expect_clean_failure(taut("run --problem " + p + outputs()), 30, "p.json:3: numTasksReveal must be at most 1000");
}

TEST_F(RunCli, TimedTaskCellIsCheckedBeforeItIsNarrowed) {
  // 2^32 + 1 would be column 1 as a 32-bit int.
  const std::string timed = write("timed.txt", "0 4294967297,1\n");
  expect_clean_failure(taut("run --map " + kMap + " --agents 2 --tasks " + timed + outputs()), 30,
                       "timed.txt:1: cell (4294967297, 1) is outside the 14x6 map");
  const std::string rows = write("rows.txt", "0 1,-4294967295\n");
  expect_clean_failure(taut("run --map " + kMap + " --agents 2 --tasks " + rows + outputs()), 30,
                       "rows.txt:1: cell (1, -4294967295) is outside the 14x6 map");
}

TEST_F(RunCli, TableCacheMustBeAFiniteNumberOfMegabytes) {
  for (const std::string v : {"inf", "-inf", "nan", "-1.0", "0.0", "1e300"}) {
    const std::string cfg = write("cache.toml", "[runner]\ntable_cache_mb = " + v + "\n[tasks]\ntype = \"random\"\n"
                                                "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
    expect_clean_failure(taut("run --config " + cfg + " --map " + kMap + " --agents 2 --tasks random" + outputs()),
                         31, "cache.toml:2:1: runner.table_cache_mb: must be in (0, ");
  }
}

TEST_F(RunCli, RunnerIntegersAreCheckedBeforeTheyAreNarrowed) {
  // 2^32 + 3 would be 3 as a 32-bit int, a valid window / stall / connectivity.
  for (const std::string key : {"window", "stall_steps", "escape_for", "escape_steps", "replan_every"}) {
    const std::string cfg = write("big.toml", "[runner]\n" + key + " = 4294967299\n[tasks]\ntype = \"random\"\n"
                                              "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
    expect_clean_failure(taut("run --config " + cfg + " --map " + kMap + " --agents 2 --tasks random" + outputs()),
                         31, "big.toml:2:1: runner." + key + ": ");
  }
  const std::string cfg = write("conn.toml", "[runner]\nconnectivity = 4294967300\n[tasks]\ntype = \"random\"\n"
                                             "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
  expect_clean_failure(taut("run --config " + cfg + " --map " + kMap + " --agents 2 --tasks random" + outputs()), 31,
                       "conn.toml:2:1: runner.connectivity: must be 4 or 8");
}

TEST_F(RunCli, ProblemInTheConfigMustBeAString) {
  const std::string cfg = write("p.toml", "[runner]\nproblem = 5\n[tasks]\ntype = \"random\"\n"
                                          "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
  expect_clean_failure(taut("run --config " + cfg + outputs()), 31, "p.toml:2:11: runner.problem: must be a string");
}

TEST_F(RunCli, TasksNoAgentCanReachAreCountedOnceAtLoad) {
  // Cell 10 (column 3, row 1) is walled in; the agents start outside.
  const std::string map = write("pocket.map", "type octile\nheight 4\nwidth 7\nmap\n..@@@..\n..@.@..\n..@@@..\n.......\n");
  write("a.agents", "2\n0\n1\n");
  write("t.tasks", "3\n10\n5\n13,10\n");
  const std::string p = write("p.json", "{\"mapFile\": \"" + fs::absolute(map).string() +
                                            "\", \"agentFile\": \"a.agents\", \"taskFile\": \"t.tasks\", "
                                            "\"teamSize\": 2, \"numTasksReveal\": 1.5}\n");
  const CliRun r = taut("run --problem " + p + " --steps 6 -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string warning = "t.tasks: 2 of 3 tasks have an errand that no agent can reach";
  const std::size_t at = r.output.find(warning);
  EXPECT_NE(at, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(warning, at + 1), std::string::npos) << r.output;
  // Timed tasks too; a task inside the reachable part alone gets no warning.
  const std::string timed = write("timed.txt", "0 3,1\n2 5,0\n");
  const CliRun t = taut("run --map " + map + " --agents 2 --tasks " + timed + " --steps 4 -q");
  ASSERT_EQ(t.code, 0) << t.output;
  EXPECT_NE(t.output.find("timed.txt: 1 of 2 tasks have an errand"), std::string::npos) << t.output;
  const std::string fine = write("fine.txt", "0 5,0\n");
  const CliRun f = taut("run --map " + map + " --agents 2 --tasks " + fine + " --steps 4 -q");
  ASSERT_EQ(f.code, 0) << f.output;
  EXPECT_EQ(f.output.find("no agent can reach"), std::string::npos) << f.output;
}

// The flags blame themselves: --rate on a LoRR problem is refused naming the
// flag, not as an unknown key the command line wrote into the config.
TEST_F(RunCli, RateOnALorrProblemBlamesTheFlag) {
  const std::string p = problem("2\n0\n1\n", "2\n5\n7\n");
  const CliRun r = taut("run --problem " + p + " --rate 5" + outputs());
  expect_clean_failure(r, 33, "--rate is for random tasks (--tasks random)");
  EXPECT_EQ(r.output.find("unknown key"), std::string::npos) << r.output;
  expect_clean_failure(taut("run --problem " + p + " --errands 3" + outputs()), 33, "--errands");
  EXPECT_EQ(taut("run --problem " + p + " --steps 5 -q").code, 0);
}

// A custom task source gets no keys it does not read: the flags for the
// built-in random source are refused naming the flag and the source.
TEST_F(RunCli, RandomTaskFlagsAreRefusedForACustomSource) {
  const std::string cfg = write("custom.toml", "[tasks]\ntype = \"mock_good_source\"\n[pipeline]\n"
                                               "stages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
  const std::string base = "run --config " + cfg + " --map " + kMap + " --agents 2 --steps 5 --plugin-path " +
                           std::string(TAUT_MOCK_PLUGIN_DIR);
  for (const char* flag : {" --rate 2", " --errands 2"}) {
    const CliRun r = taut(base + flag + outputs());
    expect_clean_failure(r, 33, std::string(flag).substr(1, std::string(flag).find(' ', 1) - 1) +
                                    " is for random tasks (--tasks random); the task source \"mock_good_source\"");
  }
  EXPECT_EQ(taut(base + " -q").code, 0);
}

// The random source takes --rate and --errands from its context, the
// config's keys otherwise: a config with rate and errands runs, and the flags win.
TEST_F(RunCli, RateAndErrandsReachTheRandomSource) {
  const std::string cfg = write("r.toml", "[tasks]\ntype = \"random\"\nrate = 0.0\npool = 0\nerrands = 1\n"
                                          "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
  // rate 0 and pool 0 in the file would serve nothing: refused...
  expect_clean_failure(taut("run --config " + cfg + " --map " + kMap + " --agents 2" + outputs()), 31, "r.toml:3:1");
  const std::string ok = write("ok.toml", "[tasks]\ntype = \"random\"\nrate = 0.1\nerrands = 1\n"
                                          "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
  const std::string base = "run --config " + ok + " --map " + kMap + " --agents 2 --steps 40 --out " + tmp("x.json");
  const CliRun slow = taut(base);
  const CliRun fast = taut(base + " --rate 3 --errands 2");
  ASSERT_EQ(slow.code, 0) << slow.output;
  ASSERT_EQ(fast.code, 0) << fast.output;
  auto finished = [](const std::string& text) {
    const std::size_t at = text.find("tasks finished ");
    return at == std::string::npos ? -1 : std::stoi(text.substr(at + 15));
  };
  EXPECT_GT(finished(fast.output), finished(slow.output)) << slow.output << fast.output;
}

TEST_F(RunCli, AConfigFolderIsRefusedAsAFolder) {
  expect_clean_failure(taut("run --config " + dir_.string() + " --map " + kMap + " --agents 2" + outputs()), 31,
                       dir_.string() + ": is a directory");
  expect_clean_failure(taut("run --config " + dir_.string() + outputs()), 31, dir_.string() + ": is a directory");
}

TEST_F(RunCli, AProblemKeyThatIsNotAStringIsAConfigError) {
  const std::string cfg = write("p5.toml", "[runner]\nproblem = 5\n[tasks]\ntype = \"random\"\n[pipeline]\n"
                                           "stages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
  expect_clean_failure(taut("run --config " + cfg + outputs()), 31, "p5.toml:2:11: runner.problem: must be a string");
}

TEST_F(RunCli, ARunShorterThan500StepsPrintsNoLast500Line) {
  const CliRun r = taut("run --map " + kMap + " --agents 2 --tasks random --rate 1 --steps 30");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tasks finished"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("last 500"), std::string::npos) << r.output;
}

// A starved stream says so: few tasks, many agents idle with none waiting.
TEST_F(RunCli, TheSummarySaysWhenTasksWereTheLimit) {
  const std::string base = "run --map " + kMap + " --agents 4 --tasks random --steps 60";
  const CliRun starved = taut(base + " --rate 0.05");
  ASSERT_EQ(starved.code, 0) << starved.output;
  EXPECT_NE(starved.output.find("tasks were the limit: "), std::string::npos) << starved.output;
  EXPECT_NE(starved.output.find("% of agent-steps idle with no task waiting"), std::string::npos) << starved.output;
  const CliRun busy = taut(base + " --rate 20");
  ASSERT_EQ(busy.code, 0) << busy.output;
  EXPECT_EQ(busy.output.find("tasks were the limit"), std::string::npos) << busy.output;
}

// On a terminal: the progress bar has an ETA, and after Ctrl-C the summary
// starts on its own line, not after the bar.
TEST_F(RunCli, OnATerminalTheBarHasAnEtaAndTheSummaryAfterCtrlCStartsOnItsOwnLine) {
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(TAUT_CLI, TAUT_CLI, "run", "--map", "maps/warehouse-20-40-10-2-1.map", "--agents", "60", "--tasks",
          "random", "--rate", "2", "--steps", "1000000", (char*)nullptr);
    _exit(127);
  }
  std::string text;
  auto read_some = [&](int ms) {
    pollfd p{master, POLLIN, 0};
    if (poll(&p, 1, ms) <= 0) return false;
    char buf[4096];
    const ssize_t n = read(master, buf, sizeof buf);
    if (n <= 0) return false;
    text.append(buf, std::size_t(n));
    return true;
  };
  for (int i = 0; i < 600 && text.find("ETA") == std::string::npos; ++i) read_some(100);
  ASSERT_NE(text.find("ETA"), std::string::npos) << text;
  kill(pid, SIGINT);
  while (read_some(5000)) {
  }
  int status = 0;
  waitpid(pid, &status, 0);
  close(master);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 21) << text;
  const std::size_t summary = text.find("run: ");
  ASSERT_NE(summary, std::string::npos) << text;
  ASSERT_GT(summary, 0u);
  EXPECT_EQ(text[summary - 1], '\n') << text;  // the terminal shows "\r\n" for "\n"
}

}  // namespace

// What happens on the floor, through the command line: a LoRR 2026 problem's
// delays, a breakdown from an events file, and the run checked against them.
namespace {

class RunFloorCli : public RunCli {};

// The summary's lines that a seed fixes (tasks and what happened on the floor).
std::string deterministic_lines(const std::string& output) {
  std::string kept;
  std::size_t at = 0;
  while (at < output.size()) {
    const std::size_t end = std::min(output.find('\n', at), output.size());
    const std::string line = output.substr(at, end - at);
    if (line.rfind("run: ", 0) == 0 || line.rfind("floor: ", 0) == 0) kept += line + "\n";
    at = end + 1;
  }
  return kept;
}

const char* kDelayConfig =
    "\"teamSize\": 6,\n\"agentCounter\": 2,\n\"delayConfig\": {\"seed\": 3, \"minDelay\": 1, \"maxDelay\": 4, "
    "\"eventModel\": \"bernoulli\", \"pDelay\": 0.05, \"durationModel\": \"uniform\"},\n";

TEST_F(RunFloorCli, AProblemsDelaysRunAndTheExecutedRunValidates) {
  const std::string p = problem("6\n0\n2\n4\n28\n31\n42\n", "4\n6,56\n10,62\n29,13\n48,3\n", kDelayConfig);
  const CliRun r = taut("run --problem " + p + " --steps 80 --out " + tmp("run.json") + " --compare-no-delays");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("agentCounter 2"), std::string::npos) << r.output;  // said once
  EXPECT_NE(r.output.find("floor: "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("floor: 0 delays"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("without delays (same seed): "), std::string::npos) << r.output;
  const CliRun v = taut("validate " + tmp("run.json"));
  EXPECT_EQ(v.code, 0) << v.output;
  // The same seed gives the same run; --delays none gives another.
  const CliRun again = taut("run --problem " + p + " --steps 80");
  ASSERT_EQ(again.code, 0) << again.output;
  ASSERT_FALSE(deterministic_lines(r.output).empty()) << r.output;
  EXPECT_EQ(deterministic_lines(r.output), deterministic_lines(again.output));
  const CliRun none = taut("run --problem " + p + " --steps 80 --delays none");
  ASSERT_EQ(none.code, 0) << none.output;
  EXPECT_NE(deterministic_lines(r.output), deterministic_lines(none.output));
}

TEST_F(RunFloorCli, ABreakdownRunValidatesAgainstItsEventsAndAMovingAgentDoesNot) {
  const std::string p = problem("6\n0\n2\n4\n28\n31\n42\n", "4\n6,56\n10,62\n29,13\n48,3\n", "\"teamSize\": 6,\n");
  const std::string events = write("events.txt", "# agent 2 stops at step 10 for 20 steps\n10 fail 2 20\n");
  const CliRun r = taut("run --problem " + p + " --steps 60 --events " + events + " --out " + tmp("run.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(", 1 breakdowns"), std::string::npos) << r.output;
  const CliRun v = taut("validate " + tmp("run.json") + " --events " + events);
  EXPECT_EQ(v.code, 0) << v.output;
  // The check has teeth: an agent that keeps moving after its breakdown fails it.
  const CliRun plain = taut("run --problem " + p + " --steps 60 --out " + tmp("plain.json"));
  ASSERT_EQ(plain.code, 0) << plain.output;
  const std::string moving = write("moving.txt", "10 fail 0 20\n10 fail 1 20\n10 fail 2 20\n10 fail 3 20\n");
  const CliRun bad = taut("validate " + tmp("plain.json") + " --events " + moving + " --leave-within 0");
  EXPECT_EQ(bad.code, 11) << bad.output;
  EXPECT_NE(bad.output.find("moves while broken down"), std::string::npos) << bad.output;
}

TEST_F(RunFloorCli, AClosedAreaIsKeptByTheExecutedRunAndAPlainRunEntersIt) {
  const std::string p = problem("6\n0\n2\n4\n28\n31\n42\n", "4\n6,56\n10,62\n29,13\n48,3\n", "\"teamSize\": 6,\n");
  const std::string events = write("events.txt", "# the middle columns close, then reopen\n5 block 6 0 3 6\n40 unblock 6 0 3 6\n");
  const CliRun r = taut("run --problem " + p + " --steps 80 --events " + events + " --out " + tmp("run.json") +
                        " --delay-prob 0.05");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("map: 2 changes applied"), std::string::npos) << r.output;
  const CliRun v = taut("validate " + tmp("run.json") + " --events " + events);
  EXPECT_EQ(v.code, 0) << v.output;
  const CliRun plain = taut("run --problem " + p + " --steps 80 --out " + tmp("plain.json"));
  ASSERT_EQ(plain.code, 0) << plain.output;
  const CliRun bad = taut("validate " + tmp("plain.json") + " --events " + events);
  EXPECT_EQ(bad.code, 11) << bad.output;
  EXPECT_NE(bad.output.find("enters closed cell"), std::string::npos) << bad.output;
}

TEST_F(RunFloorCli, BadFloorInputIsOneLineWithFileAndLine) {
  const std::string p = problem("6\n0\n2\n4\n28\n31\n42\n", "4\n6,56\n10,62\n29,13\n48,3\n", "\"teamSize\": 6,\n");
  for (const auto& [text, says] :
       {std::pair<std::string, std::string>{"5 fail 6\n", "events.txt:1: agent 6 is out of range [0, 5]"},
        {"# x\n5 block 14 0\n", "events.txt:2: column 14 is out of range [0, 13]"},
        {"-2 fail 1\n", "events.txt:1: step -2 is out of range"},
        {"5 close 1 1\n", "events.txt:1: unknown event 'close'"},
        {"5 block 10 0 5 1\n", "events.txt:1: width 5 is out of range [1, 4]"},
        {"5 unblock 1 -1\n", "events.txt:1: row -1 is out of range"}}) {
    const std::string events = write("events.txt", text);
    expect_clean_failure(taut("run --problem " + p + " --steps 20 --events " + events + outputs()), 30, says);
  }
  expect_clean_failure(taut("run --problem " + p + " --steps 20 --delay-prob 1.5" + outputs()), 33,
                       "--delay-prob 1.5");
  expect_clean_failure(taut("run --problem " + p + " --steps 20 --delays none --delay-prob 0.1" + outputs()), 33,
                       "--delay-prob with --delays none");
  // (problem() rewrites p.json: the bad delayConfig last.)
  const std::string bad_delays = problem("6\n0\n2\n4\n28\n31\n42\n", "4\n6,56\n10,62\n29,13\n48,3\n",
                                         "\"teamSize\": 6,\n\"delayConfig\": {\"minDelay\": 5, \"maxDelay\": 2, "
                                         "\"eventModel\": \"bernoulli\", \"pDelay\": 0.1},\n");
  expect_clean_failure(taut("run --problem " + bad_delays + " --steps 20" + outputs()), 30,
                       "minDelay 5 is more than maxDelay 2");
}

}  // namespace
