// The taut command line's limits and exit codes: time limits from the TOML and
// the flag (the flag wins both ways), Ctrl-C (a real SIGINT, exit 21, nothing
// written), exit 10 and 20, a failing smoother, --seed and --quiet, and usage
// mistakes that must be one short line with exit 33.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cli_support.hpp"

namespace {

using namespace cli_test;

const std::string kWall = "--map " + kFix + "wall-6x4.map --scen " + kFix + "wall-6x4.scen --agents 2";

std::string mock_config(const std::string& body) {
  return "[pipeline]\nplugin_path = [\"" + kMocks + "\"]\n" + body;
}

TEST_F(Cli, TheTomlTimeLimitAppliesAndTheFlagOverridesItBothWays) {
  const std::string out = tmp("plan.json");
  const std::string tiny = write("tiny.toml", "[pipeline]\nstages = [\"generator\"]\ntime_limit = 1e-9\n"
                                              "[generator]\ntype = \"pibt8\"\n");
  const std::string roomy = write("roomy.toml", "[pipeline]\nstages = [\"generator\"]\ntime_limit = 600\n"
                                                "[generator]\ntype = \"pibt8\"\n");
  expect_clean_failure(taut("plan " + kWall + " --config " + tiny + " --out " + out), 20, "time limit", out);
  // The flag lengthens the TOML's limit...
  const CliRun longer = taut("plan " + kWall + " --config " + tiny + " --time-limit 600 -q --out " + out);
  EXPECT_EQ(longer.code, 0) << longer.output;
  EXPECT_TRUE(fs::exists(out));
  fs::remove(out);
  // ... and shortens it.
  expect_clean_failure(taut("plan " + kWall + " --config " + roomy + " --time-limit 1e-9 --out " + out), 20,
                       "time limit", out);
}

TEST_F(Cli, BadTimeLimitsAreUsageErrors) {
  const std::string out = tmp("plan.json");
  for (const char* bad : {"nan", "0", "-1", "-inf"})
    expect_clean_failure(taut("plan " + kWall + " --config configs/raw.toml --time-limit " + bad + " --out " + out),
                         33, "--time-limit must be a positive number of seconds", out);
}

TEST_F(Cli, AGeneratorThatGivesUpExitsTenAndWritesItsValidatedPlan) {
  const std::string out = tmp("plan.json");
  const std::string cfg = write("stuck.toml", mock_config("stages = [\"g\"]\n[g]\n"
                                                                         "type = \"mock_line\"\nmax_steps = 2\n"));
  const CliRun r = taut("plan " + kWall + " --config " + cfg + " -q --out " + out);
  EXPECT_EQ(r.code, 10) << r.output;
  EXPECT_NE(r.output.find("not at their goals"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(out));
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out));
  EXPECT_FALSE(j["stats"]["solved"].get<bool>());
  EXPECT_EQ(taut("validate " + out + " --map " + kFix + "wall-6x4.map").code, 0);
}

// The bug: a smoother that fails after breaking the plan got its plan written
// and the run ended in "taut: map::at" (39).
TEST_F(Cli, AFailingSmootherOrResolverWritesNothingAndNamesTheStage) {
  const std::string out = tmp("plan.json");
  for (const char* type : {"mock_failing_smoother", "mock_failing_resolver"}) {
    const std::string cfg = write(std::string(type) + ".toml",
                                  mock_config("stages = [\"g\", \"late\"]\n[g]\ntype = \"mock_line\"\n"
                                                           "[late]\ntype = \"" + std::string(type) + "\"\n"));
    expect_clean_failure(taut("plan " + kWall + " --config " + cfg + " --out " + out), 10,
                         "late: mock stage found no solution", out);
  }
}

TEST_F(Cli, SeedPicksTheRandomQueryAndQuietSilencesStdout) {
  const std::string base = "plan --map maps/random-32-32-20.map --random 20 --config configs/raw.toml -q";
  auto starts = [&](const std::string& seed, const std::string& name) {
    const CliRun r = taut(base + " --seed " + seed + " --out " + tmp(name));
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output, "");  // --quiet: nothing at all on success
    std::vector<std::pair<int, int>> s;
    const nlohmann::json plan = nlohmann::json::parse(std::ifstream(tmp(name)));
    for (const auto& a : plan["agents"])
      s.emplace_back(a["start"][0].get<int>(), a["start"][1].get<int>());
    return s;
  };
  EXPECT_EQ(starts("7", "a.json"), starts("7", "b.json"));
  EXPECT_NE(starts("7", "a.json"), starts("8", "c.json"));
  const CliRun loud = taut_split(base.substr(0, base.size() - 3) + " --seed 7", tmp("err.txt"));
  EXPECT_EQ(loud.code, 0);
  EXPECT_TRUE(std::regex_search(loud.output, std::regex("^solved: 20 agents, makespan \\d"))) << loud.output;
  expect_clean_failure(taut(base + " --seed -1 --out " + tmp("d.json")), 33, "--seed", tmp("d.json"));
}

TEST_F(Cli, PeakMemoryIsInThePlanStats) {
  const std::string out = tmp("plan.json");
  ASSERT_EQ(taut("plan " + kWall + " --config configs/raw.toml -q --out " + out).code, 0);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out));
  ASSERT_TRUE(j["stats"].contains("peak_memory_mb"));
  EXPECT_GT(j["stats"]["peak_memory_mb"].get<double>(), 1.0);  // a process takes more than 1 MiB
}

// A real SIGINT to a real `taut plan`. The child starts with SIGINT blocked
// and the signal is sent at once, so it is pending whatever the machine's
// speed; taut unblocks it when it installs its handler, before any work, and
// must stop at its next check: exit 21, one line, no plan file.
TEST_F(Cli, CtrlCCancelsWithExit21AndWritesNothing) {
  const std::string out = tmp("plan.json");
  const std::string err = tmp("stderr.txt");
  // Blocked before fork: the child has it blocked from its first instruction.
  sigset_t set, saved;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  ASSERT_EQ(sigprocmask(SIG_BLOCK, &set, &saved), 0);
  const pid_t child = fork();
  if (child != 0) sigprocmask(SIG_SETMASK, &saved, nullptr);
  ASSERT_GE(child, 0);
  if (child == 0) {
    FILE* e = std::freopen(err.c_str(), "w", stderr);
    (void)e;
    execl(TAUT_CLI, TAUT_CLI, "plan", "--map", "maps/Berlin_1_256.map", "--scen",
          "maps/Berlin_1_256-random-20.scen", "--agents", "500", "--out", out.c_str(), (char*)nullptr);
    _exit(127);
  }
  ASSERT_EQ(kill(child, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 21);
  const std::string text = read_all(err);
  EXPECT_TRUE(std::regex_match(text, std::regex("taut: [^\n]*cancelled[^\n]*\n"))) << text;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, UsageMistakesAreOneShortLine) {
  const CliRun unknown = taut("plam --map x");
  EXPECT_EQ(unknown.code, 33);
  EXPECT_EQ(unknown.output.rfind("taut: unknown subcommand 'plam' (subcommands: plan, validate", 0), 0u)
      << unknown.output;
  const std::string out = tmp("plan.json");
  expect_clean_failure(taut("plan " + kWall + " --config " + dir_.string() + " --out " + out), 31,
                       dir_.string() + ": is a directory", out);
  expect_clean_failure(taut("plan " + kWall + " --plugin-path " + tmp("nowhere") + " --out " + out), 33,
                       "--plugin-path " + tmp("nowhere") + ": no such folder", out);
  const CliRun plugins = taut("plugins --plugin-path " + tmp("nowhere"));
  EXPECT_EQ(plugins.code, 33) << plugins.output;
  const CliRun alias = taut("plugins --path " + kMocks);
  EXPECT_EQ(alias.code, 0);
  EXPECT_NE(alias.output.find("mock_line"), std::string::npos) << alias.output;
}

TEST_F(Cli, PlanTakesPluginPath) {
  const std::string cfg = write("m.toml", "[pipeline]\nstages = [\"g\"]\n[g]\ntype = \"mock_line\"\n");
  const std::string out = tmp("plan.json");
  expect_clean_failure(taut("plan " + kWall + " --config " + cfg + " --out " + out), 32, "mock_line", out);
  const std::string one = "--map " + kFix + "wall-6x4.map --scen " + kFix + "wall-6x4.scen --agents 1";
  const CliRun r = taut("plan " + one + " --config " + cfg + " --plugin-path " + kMocks + " -q --out " + out);
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST_F(Cli, AnInvalidPlanSaysSoOnStderrInOneLine) {
  const std::string out = tmp("plan.json");
  ASSERT_EQ(taut("plan " + kWall + " --config configs/raw.toml -q --out " + out).code, 0);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(out));
  j["agents"][1]["path"][0][1] = j["agents"][0]["start"][0];
  j["agents"][1]["path"][0][2] = j["agents"][0]["start"][1];
  std::ofstream(out) << j.dump();
  const CliRun v = taut_split("validate " + out + " --map " + kFix + "wall-6x4.map", tmp("err.txt"));
  EXPECT_EQ(v.code, 11);
  EXPECT_TRUE(std::regex_match(v.errors, std::regex("taut: " + out + ": invalid: 1 colliding pair\\(s\\), \\d+ "
                                                     "obstacle hit\\(s\\), 0 malformed trajectory\\(ies\\)\n")))
      << v.errors;
  EXPECT_NE(v.output.find("collision: agents 0 and 1"), std::string::npos) << v.output;
}

// Every value that sizes an allocation has a bound: past it a flag is a usage
// error (33) naming the flag, never a bad_alloc reported as a plugin error
// or a run that silently serves no task.
TEST_F(Cli, RunFlagsThatSizeAllocationsAreBounded) {
  const std::string run = "run --map tests/fixtures/run/rooms-14x6.map --agents 2 --tasks random --steps 5 -q --out " +
                          tmp("out.json");
  for (const char* rate : {"1e10", "inf", "1e300", "1e999", "nan", "10000.5"})
    expect_clean_failure(taut(run + " --rate " + rate), 33, "--rate", tmp("out.json"));
  expect_clean_failure(taut(run + " --errands 100000000"), 33, "--errands 100000000: must be in [1, 1000]",
                       tmp("out.json"));
  const std::string no_steps = "run --map tests/fixtures/run/rooms-14x6.map --agents 2 --tasks random -q --out " +
                               tmp("out.json") + " --steps ";
  expect_clean_failure(taut(no_steps + "1e10"), 33, "--steps", tmp("out.json"));  // not an integer
  for (const char* steps : {"10000000000", "9223372036854775807"})
    expect_clean_failure(taut(no_steps + steps), 33, std::string("--steps ") + steps + ": must be in [1, 100000000]", tmp("out.json"));
  // At the bounds the run goes.
  const std::string short_run = "run --map tests/fixtures/run/rooms-14x6.map --agents 2 --tasks random --steps 2 -q";
  const CliRun most_tasks = taut(short_run + " --rate 10000 --errands 1");
  EXPECT_EQ(most_tasks.code, 0) << most_tasks.output;
  const CliRun most_errands = taut(short_run + " --rate 1 --errands 1000");
  EXPECT_EQ(most_errands.code, 0) << most_errands.output;
}

// The same bounds on the config's keys: a config error (31) at file:line:col.
TEST_F(Cli, LifelongConfigKeysThatSizeAllocationsAreBounded) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[runner]\nwindow = 1000000000\n", ":2:1: runner.window: must be in [1, 10000]"},
      {"[runner]\nwindow = 4294967297\n", ":2:1: runner.window: must be in [1, 10000]"},  // not narrowed to 1
      {"[runner]\nwindow = 20000\nreplan_every = 15000\n", ":2:1: runner.window"},
      {"[runner]\nsteps = 10000000000\n", ":2:1: runner.steps: must be in [1, 100000000]"},
      {"[runner]\ntable_cache_mb = inf\n", ":2:1: runner.table_cache_mb"},
      {"[runner]\nconnectivity = 4294967304\n", ":2:1: runner.connectivity: must be 4 or 8"},
      {"[tasks]\ntype = \"random\"\nerrands = 100000000\n", ":3:1: tasks.errands: must be in [1, 1000]"},
      {"[tasks]\ntype = \"random\"\npool = 1000000000\n", ":3:1: tasks.pool: must be in [0, 1000000]"},
      {"[tasks]\ntype = \"random\"\nrate = 1e10\n", ":3:1: tasks.rate: must be in [0, 10000]"},
      {"[tasks]\ntype = \"random\"\nrate = inf\n", ":3:1: tasks.rate"},
      {"[tasks]\ntype = \"random\"\nrate = nan\n", ":3:1: tasks.rate"}};
  int k = 0;
  for (const auto& [table, where] : cases) {
    const bool has_tasks = table.find("[tasks]") != std::string::npos;
    const std::string cfg = write("c" + std::to_string(k++) + ".toml",
                                  table + (has_tasks ? "" : "[tasks]\ntype = \"random\"\n") +
                                      "[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n");
    expect_clean_failure(taut("run --config " + cfg + " --map tests/fixtures/run/rooms-14x6.map --agents 2 "
                              "--steps 5 -q --out " + tmp("out.json")),
                         31, cfg + where, tmp("out.json"));
  }
}

// --seed -1 is not the largest seed, on every subcommand that takes seeds.
TEST_F(Cli, ANegativeSeedIsAUsageErrorOnEverySubcommand) {
  const std::string out = tmp("out.json");
  expect_clean_failure(taut("run --map tests/fixtures/run/rooms-14x6.map --agents 2 --tasks random --steps 5 -q "
                            "--seed -1 --out " + out),
                       33, "--seed", out);
  expect_clean_failure(taut("bench --map " + kFix + "wall-6x4.map --scen " + kFix +
                            "wall-6x4.scen --agents 1 --seeds 0,-1 --dry-run --out " + out),
                       33, "--seeds", out);
  const CliRun dry = taut("bench --map " + kFix + "wall-6x4.map --scen " + kFix +
                          "wall-6x4.scen --agents 1 --seeds 0,3 --dry-run --out " + out);
  EXPECT_EQ(dry.code, 0) << dry.output;
}

}  // namespace
