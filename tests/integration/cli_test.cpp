// The taut command line end to end: plans, validation, exit codes, and bad
// input that must give one clear line and leave no output file behind.
#include <poll.h>
#include <pty.h>
#include <signal.h>

#include <nlohmann/json.hpp>
#include <iterator>
#include <regex>

#include "cli_support.hpp"

namespace {

using namespace cli_test;

// Each subcommand's help shows its own usage line and every flag the README
// names; the plugin folder flag is spelled the same everywhere.
TEST_F(Cli, HelpOnEverySubcommand) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
      {"plan", {"--map", "--scen", "--agents", "--random", "--config", "--radius", "--seed",
                "--time-limit", "--out", "--quiet", "--plugin-path"}},
      {"validate", {"--map", "--config", "--show", "--plugin-path"}},
      {"plugins", {"--plugin-path"}},
      {"slice", {"--octomap", "--z-min", "--z-max", "--resolution", "--unknown", "--inflate",
                 "--min-occupied", "--min-x", "--max-x", "--min-y", "--max-y", "--plugin-path", "--out"}},
      {"run", {"--plugin-path"}},
      {"render", {"--plugin-path"}},
      {"bench", {"--plugin-path"}},
      {"report", {"--plugin-path"}}};
  for (const auto& [sub, flags] : expected) {
    const CliRun r = taut(sub + " --help");
    EXPECT_EQ(r.code, 0) << sub << ": " << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("Usage: \\S*taut " + sub + " "))) << r.output;
    for (const std::string& flag : flags)
      EXPECT_TRUE(std::regex_search(r.output, std::regex("[\\s,]" + flag + "\\b"))) << sub << " " << flag;
  }
  EXPECT_EQ(taut("plugins --help").output.find("--path "), std::string::npos);  // hidden alias
  const CliRun top = taut("--help");
  EXPECT_EQ(top.code, 0);
  for (const char* sub : {"plan", "validate", "plugins", "slice"})
    EXPECT_TRUE(std::regex_search(top.output, std::regex(std::string("\\n\\s+") + sub + "\\s"))) << sub;
  const CliRun none = taut("");
  EXPECT_EQ(none.code, 33) << none.output;
}

TEST_F(Cli, PlanWritesAValidPlanFileThatValidates) {
  const std::string out = tmp("plan.json");
  const CliRun r = taut("plan --map maps/random-32-32-20.map --scen maps/random-32-32-20-random-1.scen "
                     "--agents 60 --config configs/raw.toml --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("solved: 60 agents"), std::string::npos) << r.output;
  nlohmann::json j = nlohmann::json::parse(std::ifstream(out));
  EXPECT_EQ(j["format"], "taut-plan");
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["width"], 32);
  EXPECT_EQ(j["height"], 32);
  ASSERT_EQ(j["agents"].size(), 60u);
  EXPECT_TRUE(j["stats"]["solved"].get<bool>());
  EXPECT_GT(j["stats"]["timings_ms"]["total"].get<double>(), 0.0);
  EXPECT_TRUE(j["stats"]["timings_ms"].contains("generator"));
  for (const auto& a : j["agents"]) {
    EXPECT_DOUBLE_EQ(a["radius"].get<double>(), 0.35);
    EXPECT_EQ(a["path"].front()[1], a["start"][0]);
    EXPECT_EQ(a["path"].front()[2], a["start"][1]);
    EXPECT_EQ(a["path"].back()[1], a["goal"][0]);
    EXPECT_EQ(a["path"].back()[2], a["goal"][1]);
  }
  const CliRun v = taut("validate " + out + " --map maps/random-32-32-20.map");
  EXPECT_EQ(v.code, 0) << v.output;
  EXPECT_NE(v.output.find("ok: 60 agents"), std::string::npos) << v.output;
}

TEST_F(Cli, ValidateCatchesACollisionWrittenIntoAPlan) {
  const std::string out = tmp("plan.json");
  ASSERT_EQ(taut("plan --map " + kFix + "wall-6x4.map --scen " + kFix +
                 "wall-6x4.scen --agents 2 --config configs/raw.toml -q --out " + out).code, 0);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(out));
  // Put agent 1 on agent 0's start at t = 0.
  j["agents"][1]["path"][0][1] = j["agents"][0]["start"][0];
  j["agents"][1]["path"][0][2] = j["agents"][0]["start"][1];
  std::ofstream(out) << j.dump();
  const CliRun v = taut("validate " + out + " --map " + kFix + "wall-6x4.map");
  EXPECT_EQ(v.code, 11) << v.output;
  EXPECT_NE(v.output.find("collision: agents 0 and 1"), std::string::npos) << v.output;
}

TEST_F(Cli, ValidateRefusesAPlanForAnotherMap) {
  const std::string out = tmp("plan.json");
  ASSERT_EQ(taut("plan --map " + kFix + "wall-6x4.map --scen " + kFix +
                 "wall-6x4.scen --agents 2 --config configs/raw.toml -q --out " + out).code, 0);
  const CliRun v = taut("validate " + out + " --map maps/random-32-32-20.map");
  EXPECT_EQ(v.code, 30) << v.output;
}

TEST_F(Cli, BadMapsAndScenariosAreInputErrors) {
  const std::string out = tmp("plan.json");
  const std::string raw = " --config configs/raw.toml --out " + out;
  expect_clean_failure(taut("plan --map " + kFix + "truncated.map --random 2" + raw), 30,
                       "truncated.map:7", out);
  expect_clean_failure(taut("plan --map " + kFix + "wall-6x4.map --scen " + kFix +
                            "wrong-size.scen --agents 1" + raw), 30, "wrong-size.scen", out);
  expect_clean_failure(taut("plan --map " + kFix + "wall-6x4.map --scen " + kFix +
                            "start-on-wall.scen --agents 1" + raw), 30, "start-on-wall.scen:2", out);
  expect_clean_failure(taut("plan --map " + kFix + "wall-6x4.map --scen " + kFix +
                            "duplicate-start.scen --agents 2" + raw), 30, "duplicate-start.scen:3", out);
  expect_clean_failure(taut("plan --map " + kFix + "split-5x3.map --scen " + kFix +
                            "unreachable.scen --agents 1" + raw), 30, "unreachable.scen:2", out);
  expect_clean_failure(taut("plan --map " + kFix + "wall-6x4.map --scen " + kFix +
                            "wall-6x4.scen --agents 3" + raw), 30, "wall-6x4.scen", out);
  expect_clean_failure(taut("plan --map " + kFix + "missing.map --random 2" + raw), 30, "missing.map",
                       out);
  expect_clean_failure(taut("plan --map " + kFix + "wall-6x4.map --random 40" + raw), 30, "40", out);
}

TEST_F(Cli, BadArgumentsAreUsageErrors) {
  const std::string out = tmp("plan.json");
  const std::string base = "plan --map " + kFix + "wall-6x4.map --config configs/raw.toml --out " + out;
  expect_clean_failure(taut(base + " --random 2 --radius 0.5"), 33, "radius", out);
  expect_clean_failure(taut(base + " --random 2 --radius 0"), 33, "radius", out);
  expect_clean_failure(taut(base), 33, "--random", out);
  expect_clean_failure(taut(base + " --random 2 --agents x"), 33, "agents", out);
}

TEST_F(Cli, ConfigErrorsNameFileLineAndColumn) {
  const std::string out = tmp("plan.json");
  const std::string cfg = write("typo.toml", "[pipeline]\nstages = [\"generator\"]\n\n[generator]\n"
                                             "type = \"pibt8\"\nconectivity = 8\n");
  const CliRun r = taut("plan --map " + kFix + "wall-6x4.map --random 2 --config " + cfg + " --out " + out);
  expect_clean_failure(r, 31, cfg + ":6:1: generator.conectivity", out);
  const std::string bad = write("bad.toml", "[pipeline]\nstages = [\"generator\"\n");
  const CliRun r2 = taut("plan --map " + kFix + "wall-6x4.map --random 2 --config " + bad + " --out " + out);
  EXPECT_EQ(r2.code, 31) << r2.output;
  EXPECT_TRUE(std::regex_search(r2.output, std::regex(bad + ":\\d+:\\d+: "))) << r2.output;
}

TEST_F(Cli, PluginErrorsAreBandedAndNamed) {
  const std::string out = tmp("plan.json");
  auto config = [&](const std::string& type, const std::string& extra) {
    return write(type + ".toml", "[pipeline]\nstages = [\"generator\"]\nplugin_path = [\"" + kMocks +
                                     "\"]\n[generator]\ntype = \"" + type + "\"\n" + extra);
  };
  const std::string base = "plan --map " + kFix + "wall-6x4.map --random 2 --out " + out + " --config ";
  expect_clean_failure(taut(base + config("no_such_plugin", "")), 32, "unknown plugin type", out);
  expect_clean_failure(taut(base + config("mock_missing_symbol", "")), 32, "refused", out);
  expect_clean_failure(taut(base + config("mock_bad_abi", "")), 32, "mock_bad_abi", out);
  expect_clean_failure(taut(base + config("mock_throwing", "fail_in = \"generate\"\n")), 32,
                       "mock generate failure", out);
  expect_clean_failure(taut(base + config("mock_throwing", "fail_in = \"configure\"\n")), 32,
                       "mock configure failure", out);
}

// The example plugin's pipeline is not built here: with the plugin absent it must fail
// at the plugin lookup (32, naming the type), never as a bad config (31).
TEST_F(Cli, TheExamplePipelinesInTreeStagesAreAValidConfig) {
  // The example's resolver is built out of tree (examples/delay_resolver,
  // with its own contract test); its generator and smoother tables, as
  // shipped, must plan here with an in-tree resolver in its place.
  std::ifstream in("examples/delay_resolver/pipeline.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t resolver = text.find("\n[resolver]");
  ASSERT_NE(resolver, std::string::npos) << text;
  const std::string config = write("pipeline.toml", text.substr(0, resolver) + "\n[resolver]\ntype = \"sipp\"\n");
  const std::string out = tmp("plan.json");
  const CliRun r = taut("plan --map " + kFix + "wall-6x4.map --random 2 --config " + config + " --out " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST_F(Cli, PluginsListsKindsTypesAndRefusedFiles) {
  const CliRun r = taut("plugins --plugin-path " + kMocks);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("generator\\s+pibt8\\s+2\\s+\\S+taut_pibt8\\.so")))
      << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("graph\\s+movingai\\s+2\\s+\\(built-in\\)")));
  EXPECT_TRUE(std::regex_search(r.output, std::regex("refused " + kMocks + "/taut_mock_bad_abi\\.so: built for plugin ABI 102\\b")))
      << r.output;
  // Listing runs no module's code; loading (and so a missing symbol) is --check's.
  EXPECT_EQ(r.output.find("undefined symbol"), std::string::npos) << r.output;
  const CliRun check = taut("plugins --check " + kMocks + "/taut_mock_missing_symbol.so");
  EXPECT_EQ(check.code, 32) << check.output;
  EXPECT_NE(check.output.find("undefined symbol"), std::string::npos) << check.output;
}

TEST_F(Cli, AFailedRunKeepsAnExistingOutputFileIntact) {
  const std::string out = write("plan.json", "previous content");
  const CliRun r = taut("plan --map " + kFix + "truncated.map --random 2 --config configs/raw.toml --out " + out);
  EXPECT_EQ(r.code, 30);
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "previous content");
}

// --plugin-path means the same on every subcommand: a folder that does not
// exist is a usage error naming it, whatever else the command line says.
TEST_F(Cli, AMissingPluginFolderIsAUsageErrorOnEverySubcommand) {
  const std::string plan = tmp("plan.json");
  ASSERT_EQ(taut("plan --map " + kFix + "wall-6x4.map --random 2 --config configs/raw.toml -q --out " + plan).code, 0);
  const std::string csv = write("results.csv", "map,scenario\n");
  const std::string map = kFix + "wall-6x4.map";
  const std::string out = tmp("out.file");
  const std::vector<std::string> commands = {
      "plan --map " + map + " --random 2 --out " + out,
      "validate " + plan + " --map " + map,
      "run --map tests/fixtures/run/rooms-14x6.map --agents 2 --tasks random --steps 3 -q --out " + out,
      "render " + plan + " --map " + map + " --out " + tmp("out.svg"),
      "bench --map " + map + " --scen " + kFix + "wall-6x4.scen --agents 1 --dry-run --out " + out,
      "report " + csv + " --no-plots --out " + tmp("report"),
      "plugins"};
  for (const std::string& c : commands) {
    const CliRun r = taut(c + " --plugin-path " + tmp("nowhere"));
    expect_clean_failure(r, 33, "--plugin-path " + tmp("nowhere") + ": no such folder", out);
    EXPECT_FALSE(fs::exists(tmp("out.svg"))) << c;
  }
}

// A misspelt flag gets the nearest flag of its subcommand.
TEST_F(Cli, AMisspeltFlagGetsASuggestion) {
  const CliRun plan = taut("plan --map " + kFix + "wall-6x4.map --random 2 --confg configs/raw.toml");
  EXPECT_EQ(plan.code, 33);
  EXPECT_NE(plan.output.find("unknown option --confg; did you mean --config?"), std::string::npos) << plan.output;
  const CliRun run = taut("run --map tests/fixtures/run/rooms-14x6.map --agents 2 --tasks random --rat 2");
  EXPECT_EQ(run.code, 33);
  EXPECT_NE(run.output.find("did you mean --rate?"), std::string::npos) << run.output;
  const CliRun far = taut("plan --map " + kFix + "wall-6x4.map --random 2 --zzzzzzzz 1");
  EXPECT_EQ(far.code, 33);
  EXPECT_NE(far.output.find("unknown option --zzzzzzzz"), std::string::npos) << far.output;
  EXPECT_EQ(far.output.find("did you mean"), std::string::npos) << far.output;
}

// --config takes a bundled config's name, as bench does.
TEST_F(Cli, PlanTakesABundledConfigName) {
  const std::string out = tmp("plan.json");
  const CliRun r = taut("plan --map " + kFix + "wall-6x4.map --random 2 --config raw -q --out " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
  expect_clean_failure(taut("plan --map " + kFix + "wall-6x4.map --random 2 --config no_such_config --out " + out + "2"),
                       31, "no_such_config", out + "2");
}

// A lifelong config is for taut run: plan says so, not how to fix its stages.
TEST_F(Cli, PlanRefusesALifelongConfigAndNamesTautRun) {
  const std::string out = tmp("plan.json");
  const std::string cfg = write("mine.toml", "[runner]\nwindow = 5\n[tasks]\ntype = \"random\"\n[assigner]\n"
                                             "type = \"greedy\"\n[pipeline]\nstages = [\"generator\"]\n"
                                             "[generator]\ntype = \"pibt8\"\n");
  const CliRun r = taut("plan --map " + kFix + "wall-6x4.map --random 2 --config " + cfg + " --out " + out);
  expect_clean_failure(r, 33, cfg + " is a lifelong config", out);
  EXPECT_NE(r.output.find("taut run --config " + cfg), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("[assigner] is not a stage"), std::string::npos) << r.output;
}

// --map beside a graph stage that reads its own file would be ignored: refused.
TEST_F(Cli, MapBesideAGraphStageWithItsOwnFileIsRefused) {
  if (!fs::exists(std::string(TAUT_PLUGIN_DIR) + "/taut_octomap_slice.so")) GTEST_SKIP() << "no OctoMap plugin";
  const std::string out = tmp("plan.json");
  const std::string cfg = write("slice.toml", "[pipeline]\nstages = [\"graph\", \"generator\"]\n[graph]\n"
                                              "type = \"octomap_slice\"\nfile = \"nowhere.bt\"\n"
                                              "[generator]\ntype = \"pibt8\"\n");
  const CliRun r = taut("plan --map " + kFix + "wall-6x4.map --random 2 --config " + cfg + " --out " + out);
  expect_clean_failure(r, 33, "--map " + kFix + "wall-6x4.map: the graph stage 'graph' reads its own file (" + cfg +
                                  ":5:8: graph.file)",
                       out);
  // Without the map flag the stage reads its file (which is missing here: an input error).
  const CliRun alone = taut("plan --random 2 --config " + cfg + " --out " + out);
  EXPECT_EQ(alone.code, 30) << alone.output;
}

// An invalid plan's message says how to keep it.
TEST_F(Cli, AnInvalidPlanHintsAtKeepInvalid) {
  const std::string out = tmp("plan.json");
  const std::string cfg = write("collide.toml", "[pipeline]\nstages = [\"generator\", \"resolver\"]\nplugin_path = [\"" +
                                                    kMocks + "\"]\n[generator]\ntype = \"pibt8\"\n[resolver]\n"
                                                    "type = \"mock_colliding_resolver\"\n");
  const std::string args = "plan --map maps/random-32-32-20.map --random 8 --config " + cfg + " --out " + out;
  const CliRun r = taut(args);
  expect_clean_failure(r, 11, "--keep-invalid", out);
  const CliRun kept = taut(args + " --keep-invalid");
  EXPECT_EQ(kept.code, 11);
  EXPECT_EQ(kept.output.find("--keep-invalid"), std::string::npos) << kept.output;
  EXPECT_TRUE(fs::exists(out));
}

// A long plan shows it is working on a terminal: a line with the stages and
// the elapsed time, redrawn every second (the generator here never returns).
TEST_F(Cli, ALongPlanShowsElapsedTimeOnATerminal) {
  const std::string cfg = write("hang.toml", "[pipeline]\nstages = [\"g\"]\nplugin_path = [\"" + kMocks +
                                                 "\"]\n[g]\ntype = \"mock_throwing\"\nfail_in = \"hang\"\n");
  const std::string map = kFix + "wall-6x4.map";
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(TAUT_CLI, TAUT_CLI, "plan", "--map", map.c_str(), "--random", "2", "--config", cfg.c_str(), (char*)nullptr);
    _exit(127);
  }
  std::string text;
  for (int i = 0; i < 300 && text.find("2s elapsed") == std::string::npos; ++i) {
    pollfd p{master, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    char buf[1024];
    const ssize_t n = read(master, buf, sizeof buf);
    if (n <= 0) break;
    text.append(buf, std::size_t(n));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  close(master);
  EXPECT_NE(text.find("\rplan (graph, g): 1s elapsed, time limit 1m00s"), std::string::npos) << text;
  EXPECT_NE(text.find("\rplan (graph, g): 2s elapsed"), std::string::npos) << text;
}

}  // namespace
