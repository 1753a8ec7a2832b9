// What the commands write, end to end: through a symbolic link to its
// target, into a FIFO in place, never over one of their own inputs (exit 33
// naming the flag), never an empty run over an old output after Ctrl-C, and
// clear banded codes where the run used to end in an internal error.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "common/cli_run.hpp"
#include "common/io_helpers.hpp"

namespace fs = std::filesystem;
using taut::test_support::CliRun;
using taut::test_support::contains;
using taut::test_support::slurp;
using taut::test_support::TempDir;

namespace {

CliRun taut(const std::string& args) { return taut::test_support::run_taut(args); }

const std::string kMap = "maps/random-32-32-20.map";

// A 12 x 5 map with a wall: small, not square.
const std::string kMapText =
    "type octile\nheight 5\nwidth 12\nmap\n............\n............\n.....@@.....\n............\n"
    "............\n";

std::size_t lines_of(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

bool is_link(const std::string& p) { return fs::is_symlink(fs::symlink_status(p)); }

// One line, exit 33, naming the flag and the input; the input unchanged.
void expect_refused(const CliRun& r, const std::string& flag, const std::string& input, const std::string& before) {
  EXPECT_EQ(r.code, 33) << r.output;
  EXPECT_TRUE(contains(r.output, flag)) << r.output;
  EXPECT_TRUE(contains(r.output, "would overwrite an input")) << r.output;
  EXPECT_EQ(lines_of(r.output), 1u) << r.output;
  EXPECT_EQ(slurp(input), before) << input;
}

TEST(Outputs, APlanWrittenThroughALinkGoesToItsTargetAndTheLinkStays) {
  TempDir dir("taut_outputs");
  const std::string map = dir.write("m.map", kMapText);
  fs::create_directories(dir.path() / "plans");
  const std::string target = dir.write("plans/p.json", "old\n");
  fs::create_symlink("plans/p.json", dir.path() / "p.json");
  const CliRun r = taut("plan --map " + map + " --random 3 -q --out " + dir.file("p.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(is_link(dir.file("p.json")));
  EXPECT_TRUE(contains(slurp(target), "\"format\": \"taut-plan\"")) << slurp(target);
  EXPECT_EQ(taut("validate " + dir.file("p.json") + " --map " + map).code, 0);
}

TEST(Outputs, AFifoIsWrittenInPlaceNotReplacedByAFile) {
  TempDir dir("taut_outputs");
  const std::string map = dir.write("m.map", kMapText);
  const std::string fifo = dir.file("plan.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // A reader that never blocks: a writer that replaced the FIFO leaves it empty-handed, not hung.
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  std::string got;
  bool done = false;
  std::thread reader([&] {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n > 0) got.append(buf, std::size_t(n));
      else if (n == 0 && __atomic_load_n(&done, __ATOMIC_SEQ_CST)) break;
      else std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  const CliRun r = taut("plan --map " + map + " --random 3 -q --out " + fifo);
  __atomic_store_n(&done, true, __ATOMIC_SEQ_CST);
  reader.join();
  ::close(fd);
  EXPECT_EQ(r.code, 0) << r.output;
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_TRUE(contains(got, "\"format\": \"taut-plan\"")) << got;
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"m.map", "plan.fifo"}));
}

TEST(Outputs, PlanAndRenderRefuseToWriteOverTheirInputs) {
  TempDir dir("taut_outputs");
  const std::string map = dir.write("m.map", kMapText);
  const std::string scen =
      dir.write("m.scen", "version 1\n0\tm.map\t12\t5\t0\t0\t11\t4\t13\n0\tm.map\t12\t5\t0\t4\t11\t0\t13\n");
  // The same file under another spelling and through a link: refused all the same.
  fs::create_directories(dir.path() / "sub");
  fs::create_symlink("m.map", dir.path() / "link.map");
  for (const std::string& out : {map, dir.file("sub/../m.map"), dir.file("link.map")})
    expect_refused(taut("plan --map " + map + " --random 2 -q --out " + out), "--map", map, kMapText);
  expect_refused(taut("plan --map " + map + " --scen " + scen + " --agents 2 -q --out " + scen), "--scen", scen,
                 slurp(scen));
  // render onto its own plan (a plan may carry any name).
  const std::string plan = dir.file("p.html");
  ASSERT_EQ(taut("plan --map " + map + " --random 2 -q --out " + plan).code, 0);
  const std::string before = slurp(plan);
  expect_refused(taut("render " + plan + " --map " + map + " --out " + plan), "plan", plan, before);
  EXPECT_EQ(taut("render " + plan + " --map " + map + " -q --out " + dir.file("p.svg")).code, 0);
}

TEST(Outputs, RunRefusesToWriteOverItsProblemFilesAndOneFileTwice) {
  TempDir dir("taut_outputs");
  dir.write("m.map", kMapText);
  const std::string agents = dir.write("m.agents", "3\n0\n13\n26\n");
  const std::string tasks = dir.write("m.tasks", "2\n11,59\n48,0\n");
  const std::string problem = dir.write(
      "p.json", "{\"mapFile\": \"m.map\", \"agentFile\": \"m.agents\", \"teamSize\": 3, \"taskFile\": \"m.tasks\", "
                "\"numTasksReveal\": 1}");
  const std::string base = "run --problem " + problem + " --steps 5 -q";
  expect_refused(taut(base + " --out " + problem), "--problem", problem, slurp(problem));
  expect_refused(taut(base + " --out " + agents), "agents file", agents, slurp(agents));
  expect_refused(taut(base + " --csv " + tasks), "tasks file", tasks, slurp(tasks));
  const CliRun twice = taut(base + " --out " + dir.file("r.tpc") + " --csv " + dir.file("./r.tpc"));
  EXPECT_EQ(twice.code, 33) << twice.output;
  EXPECT_TRUE(contains(twice.output, "--out and --csv name the same file")) << twice.output;
  EXPECT_FALSE(fs::exists(dir.file("r.tpc")));
  // The problem itself runs.
  EXPECT_EQ(taut(base + " --out " + dir.file("r.tpc") + " --csv " + dir.file("r.csv")).code, 0);
}

TEST(Outputs, SliceRefusesToWriteOverItsOctomap) {
  TempDir dir("taut_outputs");
  const std::string bt = dir.file("geb.bt");
  fs::copy_file("maps/geb079.bt", bt);
  const std::string before = slurp(bt);
  expect_refused(taut("slice --octomap " + bt + " --z-min 0.2 --z-max 1.5 --out " + bt), "--octomap", bt, before);
  // Its sibling outputs count too: F.json, F.pgm, F.yaml beside F.map.
  const std::string json = dir.write("geb.json", "{}");
  expect_refused(taut("slice --octomap " + json + " --z-min 0.2 --z-max 1.5 --out " + dir.file("geb.map")),
                 "--octomap", json, "{}");
}

TEST(Outputs, RunStoppedBeforeItsFirstWindowKeepsTheOldOutputs) {
  TempDir dir("taut_outputs");
  const std::string map = dir.write("m.map", kMapText);
  // A generator that waits for Ctrl-C: the first window never ends by itself.
  const std::string config = dir.write(
      "wait.toml", "[runner]\nsteps = 50\n[tasks]\ntype = \"random\"\n[assigner]\ntype = \"greedy\"\n[pipeline]\n"
                   "stages = [\"generator\"]\nplugin_path = [\"" + std::string(TAUT_MOCK_PLUGIN_DIR) +
                   "\"]\n[generator]\ntype = \"mock_throwing\"\nfail_in = \"until_cancelled\"\n");
  const std::string out = dir.write("run.tpc", "the old run\n"), csv = dir.write("run.csv", "old,rows\n");
  const std::string log = dir.file("log.txt");
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1), ::dup2(fd, 2);
    ::execl(TAUT_CLI, TAUT_CLI, "run", "--config", config.c_str(), "--map", map.c_str(), "--agents", "3", "--out",
            out.c_str(), "--csv", csv.c_str(), "-q", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Its outputs' temporaries exist once it has started (and handles Ctrl-C).
  auto started = [&] {
    std::size_t temps = 0;
    for (const std::string& n : dir.listing()) temps += n.rfind(".run.", 0) == 0;
    return temps == 2;
  };
  for (int i = 0; i < 2000 && !started(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(started()) << slurp(log);
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << slurp(log);
  EXPECT_EQ(WEXITSTATUS(status), 21) << slurp(log);
  EXPECT_TRUE(contains(slurp(log), "nothing written")) << slurp(log);
  EXPECT_EQ(slurp(out), "the old run\n");
  EXPECT_EQ(slurp(csv), "old,rows\n");
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"log.txt", "m.map", "run.csv", "run.tpc", "wait.toml"}));
}

TEST(Outputs, RunStepsPastTheBoundIsAUsageErrorNotAnInternalOne) {
  for (const char* steps : {"9223372036854775807", "100000001"}) {
    const CliRun r = taut("run --map " + kMap + " --agents 3 --tasks random -q --steps " + steps);
    EXPECT_EQ(r.code, 33) << r.output;
    EXPECT_TRUE(contains(r.output, std::string("--steps ") + steps)) << r.output;
    EXPECT_EQ(lines_of(r.output), 1u) << r.output;
  }
}

}  // namespace
