// The Slurm side of taut bench on its own: --shard auto from an array task's
// environment (arrays from 0, from 1, with a step; lists refused), --jobs from
// SLURM_CPUS_PER_TASK, and the job array and merge scripts (array size,
// shard CSVs, time and memory asked of Slurm).
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "slurm_environment.hpp"
#include "slurm_job.hpp"
#include "taut/core/status.hpp"

namespace taut::cli {
namespace {

const char* const kArrayVariables[] = {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN",
                                       "SLURM_ARRAY_TASK_MAX", "SLURM_ARRAY_TASK_STEP", "SLURM_CPUS_PER_TASK"};

// Sets exactly the given Slurm variables for one test, and clears them after.
class SlurmEnvironment : public ::testing::Test {
 protected:
  void SetUp() override { clear(); }
  void TearDown() override { clear(); }
  static void clear() {
    for (const char* v : kArrayVariables) ::unsetenv(v);
  }
  static void set(const std::map<std::string, std::string>& values) {
    clear();
    for (const auto& [k, v] : values) ::setenv(k.c_str(), v.c_str(), 1);
  }
  // The shard of every task of an array given as Slurm sets it up.
  static std::vector<std::pair<int, int>> shards(long first, long count, long step) {
    std::vector<std::pair<int, int>> out;
    for (long i = 0; i < count; ++i) {
      set({{"SLURM_ARRAY_TASK_ID", std::to_string(first + i * step)},
           {"SLURM_ARRAY_TASK_COUNT", std::to_string(count)},
           {"SLURM_ARRAY_TASK_MIN", std::to_string(first)},
           {"SLURM_ARRAY_TASK_MAX", std::to_string(first + (count - 1) * step)},
           {"SLURM_ARRAY_TASK_STEP", std::to_string(step)}});
      const Shard s = shard_from_slurm_environment();
      out.emplace_back(s.index, s.count);
    }
    return out;
  }
  static std::string usage_message() {
    try {
      (void)shard_from_slurm_environment();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Code::UsageError);
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
  }
};

const std::vector<std::pair<int, int>> kFourShards{{0, 4}, {1, 4}, {2, 4}, {3, 4}};

TEST_F(SlurmEnvironment, AnArrayFromZeroIsShardsZeroToNMinusOne) { EXPECT_EQ(shards(0, 4, 1), kFourShards); }

TEST_F(SlurmEnvironment, AnArrayFromOneIsShiftedByItsMinimum) {
  EXPECT_EQ(shards(1, 4, 1), kFourShards);  // --array=1-4: task 1 is shard 0/4, task 4 shard 3/4
  EXPECT_EQ(shards(7, 4, 1), kFourShards);  // --array=7-10
}

TEST_F(SlurmEnvironment, ASteppedArrayIsDividedByItsStep) {
  EXPECT_EQ(shards(0, 4, 5), kFourShards);  // --array=0-15:5: tasks 0, 5, 10, 15
  EXPECT_EQ(shards(3, 4, 2), kFourShards);  // --array=3-9:2
}

TEST_F(SlurmEnvironment, WithoutAStepVariableTheStepIsOne) {
  set({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "3"}, {"SLURM_ARRAY_TASK_MIN", "1"}});
  const Shard s = shard_from_slurm_environment();
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 3);
}

TEST_F(SlurmEnvironment, AnArrayGivenAsAListIsRefused) {
  // --array=1,5,6: three tasks from 1 to 6; task 5 is not the second of 1-3.
  set({{"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_COUNT", "3"}, {"SLURM_ARRAY_TASK_MIN", "1"},
       {"SLURM_ARRAY_TASK_MAX", "6"}, {"SLURM_ARRAY_TASK_STEP", "1"}});
  EXPECT_NE(usage_message().find("give --shard K/N"), std::string::npos);
  // --array=0,1,3: task 1 would pass the range test, the maximum gives it away.
  set({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "3"}, {"SLURM_ARRAY_TASK_MIN", "0"},
       {"SLURM_ARRAY_TASK_MAX", "3"}, {"SLURM_ARRAY_TASK_STEP", "1"}});
  EXPECT_NE(usage_message().find("SLURM_ARRAY_TASK_MAX=3"), std::string::npos);
}

TEST_F(SlurmEnvironment, OutsideAnArrayTheMissingVariableIsNamed) {
  EXPECT_NE(usage_message().find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos);
  set({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "2"}});
  EXPECT_NE(usage_message().find("SLURM_ARRAY_TASK_MIN is not set"), std::string::npos);
  set({{"SLURM_ARRAY_TASK_ID", "x1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}, {"SLURM_ARRAY_TASK_MIN", "0"}});
  EXPECT_NE(usage_message().find("SLURM_ARRAY_TASK_ID='x1'"), std::string::npos);
}

TEST_F(SlurmEnvironment, JobsComeFromTheCpusPerTask) {
  EXPECT_EQ(jobs_from_slurm_environment(), std::nullopt);
  set({{"SLURM_CPUS_PER_TASK", "6"}});
  EXPECT_EQ(jobs_from_slurm_environment(), 6);
  set({{"SLURM_CPUS_PER_TASK", "5000"}});
  EXPECT_EQ(jobs_from_slurm_environment(), kMaxJobs);
  for (const char* bad : {"0", "two", "", "-3"}) {
    set({{"SLURM_CPUS_PER_TASK", bad}});
    EXPECT_THROW(jobs_from_slurm_environment(), Error) << bad;
  }
}

SlurmJob job_of(int array, int cpus) {
  SlurmJob j;
  j.name = "paper";
  j.workdir = "/home/u/study";
  j.taut = "/opt/taut/bin/taut";
  j.shard_dir = "/home/u/study/results.csv.shards";
  j.out = "/home/u/study/results.csv";
  j.run_args = {"bench", "paper.toml", "--data", "data/mapf"};
  j.runs = 24;
  j.array = array;
  j.cpus = cpus;
  j.time = slurm_time(task_seconds(6, cpus, 130.0));
  return j;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(SlurmJob, TheArrayScriptHasOneTaskPerShardEachIntoItsOwnCsv) {
  const std::string s = array_script(job_of(4, 2));
  EXPECT_TRUE(has(s, "#SBATCH --array=0-3\n")) << s;
  EXPECT_TRUE(has(s, "#SBATCH --cpus-per-task=2\n")) << s;
  EXPECT_TRUE(has(s, "#SBATCH --chdir=/home/u/study\n")) << s;
  EXPECT_TRUE(has(s, "#SBATCH --output=/home/u/study/results.csv.shards/task-%a.log\n")) << s;
  EXPECT_TRUE(has(s, "exec '/opt/taut/bin/taut' 'bench' 'paper.toml' '--data' 'data/mapf' --shard "
                     "\"${SLURM_ARRAY_TASK_ID}/4\" --out '/home/u/study/results.csv.shards/shard-'"
                     "\"${SLURM_ARRAY_TASK_ID}\"'-of-4.csv'\n"))
      << s;
  EXPECT_FALSE(has(s, "--mem")) << s;  // no per-run memory: the partition's default
  EXPECT_TRUE(has(array_script(job_of(7, 1)), "#SBATCH --array=0-6\n"));
  EXPECT_EQ(shard_csv(job_of(7, 1), 3), "/home/u/study/results.csv.shards/shard-3-of-7.csv");
}

TEST(SlurmJob, TheMergeScriptJoinsEveryShardThatWroteACsvIntoTheResults) {
  const std::string s = merge_script(job_of(4, 2));
  EXPECT_TRUE(has(s, "for k in $(seq 0 3); do\n")) << s;
  EXPECT_TRUE(has(s, "f='/home/u/study/results.csv.shards/shard-'\"${k}\"'-of-4.csv'\n")) << s;
  EXPECT_TRUE(has(s, "'/opt/taut/bin/taut' 'bench' '--merge' \"${shards[@]}\" --out "
                     "'/home/u/study/results.csv' || exit $?\n"))
      << s;
  // Fewer rows than the sweep's runs: the log says what to do.
  EXPECT_TRUE(has(s, "if [ \"$rows\" -lt 24 ]; then\n")) << s;
  EXPECT_TRUE(has(s, "give the same taut bench --slurm command again")) << s;
  EXPECT_TRUE(has(s, "#SBATCH --output=/home/u/study/results.csv.shards/merge.log\n")) << s;
  EXPECT_FALSE(has(s, "--array")) << s;
}

TEST(SlurmJob, TimeIsTheTasksKillDeadlinesWithAMargin) {
  // 6 runs, 2 at a time, killed after 130 s: 3 rounds x 130 x 1.25 + 300 = 787.5 s -> 14 min.
  EXPECT_DOUBLE_EQ(task_seconds(6, 2, 130.0), 787.5);
  EXPECT_TRUE(has(array_script(job_of(4, 2)), "#SBATCH --time=0-00:14:00\n"));
  EXPECT_DOUBLE_EQ(task_seconds(7, 2, 10.0), 4 * 10.0 * 1.25 + 300.0);  // a last round of one run
  EXPECT_EQ(slurm_time(60.0), "0-00:01:00");
  EXPECT_EQ(slurm_time(61.0), "0-00:02:00");  // rounded up, never down
  EXPECT_EQ(slurm_time(90000.0), "1-01:00:00");
  EXPECT_DOUBLE_EQ(parse_slurm_time("01:30:00"), 5400.0);
  EXPECT_DOUBLE_EQ(parse_slurm_time("2-03:04:05"), ((2 * 24 + 3) * 60 + 4) * 60 + 5.0);
  EXPECT_DOUBLE_EQ(parse_slurm_time("48:00:00"), 48 * 3600.0);
  for (const char* bad : {"90", "1:30", "00:61:00", "00:00:00", "1-25:00:00", "x", "-1:00:00", "1:00:00 "})
    EXPECT_THROW(parse_slurm_time(bad), Error) << bad;
}

TEST(SlurmJob, MemoryPerRunAsksForEveryRunOfATaskAndTellsTheRuns) {
  EXPECT_EQ(parse_memory_mb("500"), 500);
  EXPECT_EQ(parse_memory_mb("500M"), 500);
  EXPECT_EQ(parse_memory_mb("4G"), 4096);
  EXPECT_EQ(parse_memory_mb("1.5g"), 1536);
  EXPECT_EQ(parse_memory_mb("2048K"), 2);
  EXPECT_EQ(parse_memory_mb("1T"), 1024 * 1024);
  for (const char* bad : {"", "0", "-4G", "4X", "G", "0.5", "4 G"}) EXPECT_THROW(parse_memory_mb(bad), Error) << bad;
  EXPECT_EQ(task_memory_mb(2, 1000), 2456);  // 2 x 1000 x 1.1 + 256
  SlurmJob j = job_of(4, 2);
  j.run_mem_mb = 1000;
  const std::string s = array_script(j);
  EXPECT_TRUE(has(s, "#SBATCH --mem=2456M\n")) << s;
  EXPECT_TRUE(has(s, "export TAUT_MEMORY_LIMIT_MB=1000\n")) << s;
}

TEST(SlurmJob, APartitionIsAskedForByBothJobs) {
  SlurmJob j = job_of(4, 2);
  EXPECT_FALSE(has(array_script(j), "--partition"));
  j.partition = "short";
  EXPECT_TRUE(has(array_script(j), "#SBATCH --partition=short\n"));
  EXPECT_TRUE(has(merge_script(j), "#SBATCH --partition=short\n"));
}

TEST(SlurmJob, IndexListsAreSlurmRanges) {
  EXPECT_EQ(index_list({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(index_list({1, 3, 4, 5}), "1,3-5");
  EXPECT_EQ(index_list({2}), "2");
  EXPECT_EQ(index_list({0, 2, 4}), "0,2,4");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
}

}  // namespace
}  // namespace taut::cli
