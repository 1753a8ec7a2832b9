// taut bench --slurm end to end without a cluster: a stand-in sbatch on PATH
// records what it is given; the array script is run here as Slurm would run
// each task (SLURM_ARRAY_TASK_ID set), and so is the merge script. Covers
// the submission (the array, then the merge with --dependency=afterany on
// its id), resubmitting only unfinished tasks, merging when all are done,
// --shard auto and --jobs inside an allocation, and the refusals.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/cli_run.hpp"
#include "common/io_helpers.hpp"

namespace fs = std::filesystem;

namespace {

using taut::test_support::CliRun;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The keys (first five fields) of a results CSV's rows.
std::multiset<std::string> keys_of(const std::string& csv) {
  std::multiset<std::string> keys;
  const std::vector<std::string> lines = lines_of(slurp(csv));
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::string key;
    std::istringstream fields(lines[i]);
    for (int f = 0; f < 5; ++f) {
      std::string v;
      std::getline(fields, v, ',');
      key += v + " ";
    }
    keys.insert(key);
  }
  return keys;
}

// Environment variables set for one test, restored after.
class ScopedEnv {
 public:
  void set(const std::string& name, const std::string& value) {
    if (!saved_.count(name)) {
      const char* old = std::getenv(name.c_str());
      saved_[name] = old ? std::optional<std::string>(old) : std::nullopt;
    }
    ::setenv(name.c_str(), value.c_str(), 1);
  }
  ~ScopedEnv() {
    for (const auto& [name, value] : saved_)
      if (value) ::setenv(name.c_str(), value->c_str(), 1);
      else ::unsetenv(name.c_str());
  }

 private:
  std::map<std::string, std::optional<std::string>> saved_;
};

class BenchSlurm : public ::testing::Test {
 protected:
  BenchSlurm() : dir_("taut_bench_slurm") {
    // 12 runs: 3 agent counts x 2 configs x 2 seeds.
    sweep_ = dir_.write("study.toml",
                        "[sweep]\nconfigs = [\"raw\", \"default\"]\nagents = [4, 8, 12]\nseeds = [0, 1]\n"
                        "time_limit = 20.0\n[[instances]]\nmap = \"random-32-32-20.map\"\n"
                        "scens = [\"random-32-32-20-random-1.scen\"]\n");
    out_ = dir_.file("results.csv");
    shards_ = out_ + ".shards";
    fs::create_directories(dir_.file("bin"));
  }
  // A stand-in sbatch: appends its arguments to calls.txt, prints the next id.
  void fake_sbatch(const std::string& body) {
    const std::string path = dir_.file("bin/sbatch");
    std::ofstream(path) << "#!/bin/sh\n" << body;
    ::chmod(path.c_str(), 0755);
    env_.set("PATH", dir_.file("bin") + ":/usr/bin:/bin");
  }
  void recording_sbatch() {
    fake_sbatch("echo \"$*\" >> '" + dir_.file("calls.txt") +
                "'\nn=$(wc -l < '" + dir_.file("calls.txt") + "')\necho \"$((4100 + n));testcluster\"\n");
  }
  std::string bench(const std::string& flags) const {
    return "bench " + sweep_ + " --data maps --slurm " + flags + " --out " + out_;
  }
  // Runs SHARDS/array.sbatch as Slurm runs array task `k`.
  CliRun run_task(int k) const {
    return taut::test_support::run_command("SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " bash " + shards_ +
                                           "/array.sbatch");
  }
  std::vector<std::string> calls() const { return lines_of(slurp(dir_.file("calls.txt"))); }
  std::vector<std::string> shard_runs(int k, int n) const {
    return lines_of(taut::test_support::run_taut("bench " + sweep_ + " --data maps --dry-run --shard " +
                                                 std::to_string(k) + "/" + std::to_string(n))
                        .output);
  }

  taut::test_support::TempDir dir_;
  ScopedEnv env_;
  std::string sweep_, out_, shards_;
};

TEST_F(BenchSlurm, SubmitsTheArrayThenTheMergeAfterItAndPrintsBothIds) {
  recording_sbatch();
  const CliRun r = taut::test_support::run_taut(bench("--array 4 --submit"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4101 4102\n"), std::string::npos) << r.output;
  const std::vector<std::string> c = calls();
  ASSERT_EQ(c.size(), 2u) << r.output;
  EXPECT_EQ(c[0], "--parsable --array=0-3 " + shards_ + "/array.sbatch");
  // The cluster's name after the id is not part of it.
  EXPECT_EQ(c[1], "--parsable --dependency=afterany:4101 " + shards_ + "/merge.sbatch");
  const std::string script = slurp(shards_ + "/array.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-3\n"), std::string::npos) << script;
  // 3 runs a task, one at a time, each killed after 2 x 20 + 10 s: 3 x 50 x 1.25 + 300 s = 8 min 7.5 s -> 9 min.
  EXPECT_NE(script.find("#SBATCH --time=0-00:09:00\n"), std::string::npos) << script;
}

TEST_F(BenchSlurm, WithoutSubmitItPrintsTheCommandsAndSubmitsNothing) {
  recording_sbatch();
  const CliRun r = taut::test_support::run_taut(bench("--array 3 --jobs 2 --time 00:20:00"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("jobid=$(sbatch --parsable --array=0-2 '" + shards_ +
                          "/array.sbatch') && sbatch --dependency=afterany:${jobid%%;*} '" + shards_ +
                          "/merge.sbatch'\n"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_.file("calls.txt")));
  const std::string script = slurp(shards_ + "/array.sbatch");
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=00:20:00\n"), std::string::npos) << script;
}

TEST_F(BenchSlurm, EachTaskRunsItsShardAndAGivenAgainOnlyUnfinishedTasksAreSubmitted) {
  recording_sbatch();
  ASSERT_EQ(taut::test_support::run_taut(bench("--array 4")).code, 0);
  for (int k : {0, 2, 3}) {
    const CliRun t = run_task(k);
    ASSERT_EQ(t.code, 0) << t.output;
    const std::string csv = shards_ + "/shard-" + std::to_string(k) + "-of-4.csv";
    // Exactly the runs of --shard k/4.
    std::multiset<std::string> expected;
    for (const std::string& run : shard_runs(k, 4)) expected.insert(run);
    EXPECT_EQ(keys_of(csv).size(), expected.size()) << t.output;
  }
  // Task 1 dies after one run: its CSV holds that run only.
  {
    const std::string csv = shards_ + "/shard-1-of-4.csv";
    const CliRun t = run_task(1);
    ASSERT_EQ(t.code, 0) << t.output;
    std::vector<std::string> lines = lines_of(slurp(csv));
    ASSERT_EQ(lines.size(), 4u);
    std::ofstream(csv, std::ios::trunc) << lines[0] << '\n' << lines[1] << '\n';
  }
  const std::string kept = slurp(shards_ + "/shard-1-of-4.csv");
  const CliRun again = taut::test_support::run_taut(bench("--array 4 --submit"));
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("10 already done, task(s) 1 to run"), std::string::npos) << again.output;
  ASSERT_EQ(calls().size(), 2u);
  EXPECT_EQ(calls()[0], "--parsable --array=1 " + shards_ + "/array.sbatch");
  // The resubmitted task skips its finished run, keeps its row as it was, runs the other two.
  const CliRun t = run_task(1);
  ASSERT_EQ(t.code, 0) << t.output;
  EXPECT_NE(t.output.find("1 of 3 runs already in"), std::string::npos) << t.output;
  const std::string now = slurp(shards_ + "/shard-1-of-4.csv");
  EXPECT_EQ(now.substr(0, kept.size()), kept);
  EXPECT_EQ(keys_of(shards_ + "/shard-1-of-4.csv").size(), 3u);
  // The merge job joins the four shards: every run once.
  const CliRun m = taut::test_support::run_command("bash " + shards_ + "/merge.sbatch");
  ASSERT_EQ(m.code, 0) << m.output;
  const std::multiset<std::string> merged = keys_of(out_);
  EXPECT_EQ(merged.size(), 12u);
  EXPECT_EQ(std::set<std::string>(merged.begin(), merged.end()).size(), 12u);
  // All done: given again, it merges itself and submits nothing.
  fs::remove(out_);
  const CliRun done = taut::test_support::run_taut(bench("--array 4 --submit"));
  ASSERT_EQ(done.code, 0) << done.output;
  EXPECT_NE(done.output.find("all 12 runs are in the 4 shard(s)"), std::string::npos) << done.output;
  EXPECT_EQ(calls().size(), 2u);
  EXPECT_EQ(keys_of(out_), merged);
}

TEST_F(BenchSlurm, ShardAutoAndJobsComeFromTheArrayTask) {
  ScopedEnv env;
  // --array=1-3: task 3 is shard 2/3.
  env.set("SLURM_ARRAY_TASK_ID", "3");
  env.set("SLURM_ARRAY_TASK_COUNT", "3");
  env.set("SLURM_ARRAY_TASK_MIN", "1");
  env.set("SLURM_ARRAY_TASK_MAX", "3");
  env.set("SLURM_CPUS_PER_TASK", "3");
  const CliRun r = taut::test_support::run_taut("bench " + sweep_ + " --data maps --dry-run --shard auto");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(lines_of(r.output), shard_runs(2, 3));
  const std::string csv = dir_.file("auto.csv");
  const CliRun run = taut::test_support::run_taut("bench " + sweep_ + " --data maps --shard auto --out " + csv);
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("bench: 3 run(s) at a time (SLURM_CPUS_PER_TASK"), std::string::npos) << run.output;
  EXPECT_EQ(keys_of(csv).size(), 4u);
  const CliRun given = taut::test_support::run_taut("bench " + sweep_ + " --data maps --jobs 1 --dry-run");
  EXPECT_EQ(given.output.find("at a time"), std::string::npos) << given.output;
}

TEST_F(BenchSlurm, ShardAutoOutsideAnArrayIsAUsageError) {
  const CliRun r = taut::test_support::run_taut("bench " + sweep_ + " --data maps --shard auto --out " + out_);
  EXPECT_EQ(r.code, 33) << r.output;
  EXPECT_NE(r.output.find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(BenchSlurm, BadFlagsAreOneLineAndExit33WritingNothing) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {bench("--array 13"), "--array 13: the sweep has only 12 run(s)"},
      {bench("--array 0"), "--array 0"},
      {bench("--time 90"), "--time '90'"},
      {bench("--mem 4X"), "--mem '4X'"},
      {bench("--partition 'a b'"), "--partition 'a b'"},
      {bench("--shard 0/2"), "drop --shard"},
      {bench("--dry-run"), "drop --dry-run"},
      {"bench " + sweep_ + " --data maps --submit --out " + out_, "--submit needs --slurm"},
      {"bench " + sweep_ + " --data maps --time 00:10:00 --out " + out_, "--time needs --slurm"},
      {"bench " + sweep_ + " --data maps --slurm", "--slurm needs --out"},
  };
  for (const auto& [args, says] : cases) {
    const CliRun r = taut::test_support::run_taut(args);
    EXPECT_EQ(r.code, 33) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(lines_of(r.output).size(), 1u) << r.output;
    EXPECT_FALSE(fs::exists(shards_)) << args;
  }
}

TEST_F(BenchSlurm, SbatchMissingOrFailingIsOneLineExit33) {
  env_.set("PATH", dir_.file("bin"));  // no sbatch there
  CliRun r = taut::test_support::run_taut(bench("--submit"));
  EXPECT_EQ(r.code, 33) << r.output;
  EXPECT_NE(r.output.find("sbatch is not on PATH"), std::string::npos) << r.output;
  EXPECT_EQ(lines_of(r.output).size(), 2u) << r.output;  // the plan of the jobs, then the error
  fake_sbatch("echo 'sbatch: error: invalid partition specified: nope' >&2\nexit 1\n");
  r = taut::test_support::run_taut(bench("--submit --partition nope"));
  EXPECT_EQ(r.code, 33) << r.output;
  EXPECT_NE(r.output.find("failed (exit 1): sbatch: error: invalid partition specified: nope"), std::string::npos)
      << r.output;
  fake_sbatch("echo 'Submitted batch job'\n");
  r = taut::test_support::run_taut(bench("--submit"));
  EXPECT_EQ(r.code, 33) << r.output;
  EXPECT_NE(r.output.find("printed no job id"), std::string::npos) << r.output;
}

// --mem is each run's memory, here as on a cluster: a run past it is killed
// at once (not at its kill deadline) and its row says so.
TEST_F(BenchSlurm, ARunOverItsMemoryIsKilledAsOutOfMemory) {
  const std::string hog = dir_.write("hog.toml", "[pipeline]\nstages = [\"generator\"]\nplugin_path = [\"" +
                                                     std::string(TAUT_MOCK_PLUGIN_DIR) +
                                                     "\"]\n[generator]\ntype = \"mock_throwing\"\n"
                                                     "fail_in = \"hog\"\n");
  const std::string csv = dir_.file("hog.csv");
  const CliRun r = taut::test_support::run_taut(
      "bench --map maps/random-32-32-20.map --scen maps/random-32-32-20-random-1.scen --agents 2 --config " + hog +
      " --mem 300M --kill-after 60 --out " + csv);
  const std::vector<std::string> lines = lines_of(slurp(csv));
  ASSERT_EQ(lines.size(), 2u) << r.output;
  EXPECT_NE(lines[1].find(",out_of_memory,"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("over the run's memory (--mem)"), std::string::npos) << lines[1];
  const CliRun bad = taut::test_support::run_taut("bench " + sweep_ + " --data maps --mem 0 --out " + csv);
  EXPECT_EQ(bad.code, 33) << bad.output;
}

// A task resubmitted while the first one still runs (or two sweeps given one
// --out) must not interleave rows: the second writer is refused at once.
TEST_F(BenchSlurm, ASecondWriterOfTheSameCsvIsRefused) {
  const std::string hang = dir_.write("hang.toml", "[pipeline]\nstages = [\"generator\"]\nplugin_path = [\"" +
                                                       std::string(TAUT_MOCK_PLUGIN_DIR) +
                                                       "\"]\n[generator]\ntype = \"mock_throwing\"\n"
                                                       "fail_in = \"hang\"\n");
  const std::string csv = dir_.file("shared.csv");
  const std::string sweep = "bench --map maps/random-32-32-20.map --scen maps/random-32-32-20-random-1.scen "
                            "--agents 2 --config " + hang + " --kill-after 3 --out " + csv;
  FILE* first = popen((std::string(TAUT_CLI) + " " + sweep + " 2>&1").c_str(), "r");
  ASSERT_NE(first, nullptr);
  for (int i = 0; i < 200 && slurp(csv).empty(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_FALSE(slurp(csv).empty());
  const CliRun second = taut::test_support::run_taut(sweep);
  EXPECT_EQ(second.code, 30) << second.output;
  EXPECT_NE(second.output.find(csv + ": another taut bench is writing it"), std::string::npos) << second.output;
  EXPECT_EQ(lines_of(second.output).size(), 1u) << second.output;
  pclose(first);
  // The first one's row, once; afterwards the file is free again.
  EXPECT_EQ(keys_of(csv).size(), 1u);
  EXPECT_EQ(lines_of(slurp(csv)).size(), 2u);
  const CliRun after = taut::test_support::run_taut(sweep);
  EXPECT_EQ(after.code, 0) << after.output;
  EXPECT_NE(after.output.find("1 of 1 runs already in"), std::string::npos) << after.output;
}

}  // namespace
