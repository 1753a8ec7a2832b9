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

}  // namespace
