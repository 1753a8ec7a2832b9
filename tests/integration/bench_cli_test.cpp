// taut bench, taut report and taut plan --keep-invalid end to end: resume,
// a crashing / failing / hanging run costing one row, Ctrl-C, shards, merge,
// kept invalid plans, and report medians recomputed here from the CSV.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/io_helpers.hpp"
#include "common/cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using Row = std::map<std::string, std::string>;

using taut::test_support::CliRun;

CliRun taut(const std::string& args) { return taut::test_support::run_taut(args); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A small CSV reader of its own (quoted fields, doubled quotes).
std::vector<Row> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> recs(1);
  std::string field;
  bool quoted = false;
  const std::string text = slurp(path);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted && c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
    else if (c == '"') quoted = !quoted;
    else if (!quoted && c == ',') recs.back().push_back(field), field.clear();
    else if (!quoted && c == '\n') recs.back().push_back(field), field.clear(), recs.emplace_back();
    else field += c;
  }
  recs.pop_back();
  std::vector<Row> rows;
  for (std::size_t r = 1; r < recs.size(); ++r) {
    EXPECT_EQ(recs[r].size(), recs[0].size()) << "record " << r;
    Row row;
    for (std::size_t c = 0; c < recs[0].size() && c < recs[r].size(); ++c) row[recs[0][c]] = recs[r][c];
    rows.push_back(row);
  }
  return rows;
}

std::string key(const Row& r) {
  return r.at("scenario") + " " + r.at("agents") + " agents " + r.at("config") + " seed " + r.at("seed");
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

const std::string kMap = "maps/random-32-32-20.map";
const std::string kScen = "maps/random-32-32-20-random-1.scen";
const std::string kInstance = " --map " + kMap + " --scen " + kScen;

class Bench : public ::testing::Test {
 protected:
  Bench() : dir_("taut_bench") {}
  std::string tmp(const std::string& name) const { return dir_.file(name); }
  // A pipeline of the mock generator that fails as `fail_in` says.
  std::string failing_config(const std::string& name, const std::string& fail_in) const {
    return dir_.write(name + ".toml", "[pipeline]\nstages = [\"generator\"]\nplugin_path = [\"" +
                                          std::string(TAUT_MOCK_PLUGIN_DIR) +
                                          "\"]\n[generator]\ntype = \"mock_throwing\"\nfail_in = \"" + fail_in +
                                          "\"\n");
  }
  taut::test_support::TempDir dir_;
};

TEST_F(Bench, ResumeSkipsRowsAlreadyThereAndRedoesAPartialOne) {
  const std::string csv = tmp("r.csv");
  CliRun r = taut("bench" + kInstance + " --agents 2,3 --config raw --out " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(read_csv(csv).size(), 2u);
  const std::string before = slurp(csv);
  // A kill in the middle of a row's write leaves a partial last line.
  std::ofstream(csv, std::ios::app) << "random-32-32-20,random-32-32-20-random-1,4,raw,0,sol";
  r = taut("bench" + kInstance + " --agents 2,3,4 --config raw --out " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 of 3 runs already in"), std::string::npos) << r.output;
  const std::string after = slurp(csv);
  EXPECT_EQ(after.substr(0, before.size()), before);  // the old rows, untouched
  const std::vector<Row> rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 3u) << after;
  EXPECT_EQ(rows[2].at("agents"), "4");
  EXPECT_EQ(rows[2].at("status"), "solved");
  EXPECT_EQ(rows[2].at("solved"), "1");
  EXPECT_GT(std::stod(rows[2].at("makespan")), 0.0);
  EXPECT_GT(std::stod(rows[2].at("peak_rss_mb")), 0.0);
  // Nothing left to do: no new row.
  r = taut("bench" + kInstance + " --agents 2,3,4 --config raw --out " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(csv), after);
}

TEST_F(Bench, ACrashingOrFailingRunIsOneRowAndTheSweepGoesOn) {
  const std::string csv = tmp("f.csv");
  const std::string crash = failing_config("crash", "abort"), error = failing_config("error", "generate");
  const CliRun r = taut("bench" + kInstance + " --agents 2,3 --jobs 2 --config " + crash + "," + error +
                        ",raw --out " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<Row> rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 6u) << r.output;
  std::map<std::string, int> by_status;
  for (const Row& row : rows) {
    ++by_status[row.at("config") + ":" + row.at("status")];
    EXPECT_EQ(row.at("solved"), row.at("config") == "raw" ? "1" : "0") << key(row);
    if (row.at("config") == "crash") {
      EXPECT_EQ(row.at("exit_code"), "") << key(row);
      EXPECT_NE(row.at("message").find("signal " + std::to_string(SIGABRT)), std::string::npos) << row.at("message");
    }
    if (row.at("config") == "error") {
      EXPECT_EQ(row.at("exit_code"), "32");
      EXPECT_NE(row.at("message").find("mock generate failure"), std::string::npos) << row.at("message");
    }
  }
  EXPECT_EQ(by_status["crash:crashed"], 2);
  EXPECT_EQ(by_status["error:error"], 2);
  EXPECT_EQ(by_status["raw:solved"], 2);
}

// --plugin-path reaches every run: a config naming a plugin only that folder has
// (without it each run would stop at the unknown type, exit 32).
TEST_F(Bench, PluginPathReachesEveryRun) {
  const std::string cfg = dir_.write("line.toml", "[pipeline]\nstages = [\"generator\"]\n[generator]\n"
                                                  "type = \"mock_line\"\n");
  const std::string csv = tmp("p.csv");
  const CliRun r = taut("bench" + kInstance + " --agents 1 --config " + cfg + " --plugin-path " +
                        std::string(TAUT_MOCK_PLUGIN_DIR) + " --out " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<Row> rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 1u) << r.output;
  // The plugin was found (it walks through walls, so its plan is invalid: 11).
  EXPECT_EQ(rows[0].at("exit_code"), "11") << rows[0].at("message");
  EXPECT_EQ(rows[0].at("message").find("unknown plugin type"), std::string::npos) << rows[0].at("message");
}

TEST_F(Bench, AHangingRunIsKilledAtItsDeadlineAsOneRow) {
  const std::string csv = tmp("h.csv");
  const std::string hang = failing_config("hang", "hang");
  const CliRun r = taut("bench" + kInstance + " --agents 2 --config " + hang + " --kill-after 1 --out " + csv);
  // Its only run failed: the sweep says so with exit 10.
  ASSERT_EQ(r.code, 10) << r.output;
  EXPECT_NE(r.output.find("every run failed (1 of 1)"), std::string::npos) << r.output;
  const std::vector<Row> rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("status"), "timeout");
  EXPECT_EQ(rows[0].at("solved"), "0");
  EXPECT_GE(std::stod(rows[0].at("wall_ms")), 1000.0);
  EXPECT_NE(rows[0].at("message").find("time-out"), std::string::npos);
}

TEST_F(Bench, CtrlCKeepsFinishedRowsDropsTheStoppedRunAndExits21) {
  const std::string csv = tmp("c.csv");
  const std::string hang = failing_config("hang", "hang");
  const std::string out = tmp("c.log");
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1), dup2(fd, 2);
    execl(TAUT_CLI, TAUT_CLI, "bench", "--map", kMap.c_str(), "--scen", kScen.c_str(), "--agents", "2",
          "--config", ("raw," + hang).c_str(), "--jobs", "1", "--out", csv.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait (bounded) for the raw run's row; the hang run is then under way.
  for (int i = 0; i < 1200 && (!fs::exists(csv) || read_csv(csv).size() < 1); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(read_csv(csv).size(), 1u) << slurp(out);
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << slurp(out);
  EXPECT_EQ(WEXITSTATUS(status), 21) << slurp(out);
  const std::vector<Row> rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 1u) << slurp(csv);
  EXPECT_EQ(rows[0].at("config"), "raw");
  EXPECT_NE(slurp(out).find("cancelled with 1 run(s) left"), std::string::npos) << slurp(out);
}

TEST_F(Bench, ShardsPartitionTheRunsExactly) {
  const std::string sweep = " --agents 1,2,3,4,5,6,7 --config raw,default" + kInstance + " --dry-run";
  const CliRun all = taut("bench" + sweep);
  ASSERT_EQ(all.code, 0) << all.output;
  const std::vector<std::string> runs = lines(all.output);
  ASSERT_EQ(runs.size(), 14u);
  std::multiset<std::string> seen;
  for (int k = 0; k < 3; ++k) {
    const CliRun part = taut("bench" + sweep + " --shard " + std::to_string(k) + "/3");
    ASSERT_EQ(part.code, 0) << part.output;
    const std::vector<std::string> mine = lines(part.output);
    std::vector<std::string> expected;
    for (std::size_t i = static_cast<std::size_t>(k); i < runs.size(); i += 3) expected.push_back(runs[i]);
    EXPECT_EQ(mine, expected) << "shard " << k;
    seen.insert(mine.begin(), mine.end());
  }
  EXPECT_EQ(seen, std::multiset<std::string>(runs.begin(), runs.end()));
  for (const char* bad : {"3/3", "-1/3", "1/0", "1", "a/b", "1/2x"})
    EXPECT_EQ(taut("bench" + sweep + " --shard " + bad).code, 33) << bad;
}

TEST_F(Bench, MergeJoinsShardsAndDropsDuplicates) {
  const std::string sweep = "bench" + kInstance + " --agents 2,3 --config raw,smooth";
  ASSERT_EQ(taut(sweep + " --shard 0/2 --out " + tmp("a.csv")).code, 0);
  ASSERT_EQ(taut(sweep + " --shard 1/2 --out " + tmp("b.csv")).code, 0);
  ASSERT_EQ(read_csv(tmp("a.csv")).size(), 2u);
  ASSERT_EQ(read_csv(tmp("b.csv")).size(), 2u);
  const CliRun m = taut("bench --merge " + tmp("a.csv") + " " + tmp("b.csv") + " " + tmp("a.csv") + " --out " +
                        tmp("all.csv"));
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_NE(m.output.find("4 rows, 2 duplicate(s) dropped"), std::string::npos) << m.output;
  std::set<std::string> merged;
  for (const Row& r : read_csv(tmp("all.csv"))) EXPECT_TRUE(merged.insert(key(r)).second) << key(r);
  const std::vector<std::string> all = lines(taut(sweep + " --dry-run").output);
  EXPECT_EQ(merged, std::set<std::string>(all.begin(), all.end()));
  // A file that is not a results CSV is an input error naming it.
  const std::string junk = dir_.write("junk.csv", "a,b\n1,2\n");
  const CliRun bad = taut("bench --merge " + junk + " --out " + tmp("x.csv"));
  EXPECT_EQ(bad.code, 30) << bad.output;
  EXPECT_NE(bad.output.find(junk), std::string::npos) << bad.output;
}

TEST_F(Bench, KeepInvalidWritesTheConflictsAndStillExits11) {
  const std::string config =
      dir_.write("collide.toml", "[pipeline]\nstages = [\"generator\", \"resolver\"]\nplugin_path = [\"" +
                                     std::string(TAUT_MOCK_PLUGIN_DIR) +
                                     "\"]\n[generator]\ntype = \"pibt8\"\n[resolver]\ntype = "
                                     "\"mock_colliding_resolver\"\n");
  const std::string plan = tmp("p.json");
  const std::string args = "plan" + kInstance + " --agents 8 --config " + config + " --out " + plan;
  CliRun r = taut(args);
  EXPECT_EQ(r.code, 11) << r.output;
  EXPECT_FALSE(fs::exists(plan));
  r = taut(args + " --keep-invalid");
  EXPECT_EQ(r.code, 11) << r.output;
  ASSERT_TRUE(fs::exists(plan)) << r.output;
  const nlohmann::json j = nlohmann::json::parse(slurp(plan));
  EXPECT_EQ(j["stats"]["solved"], false);
  const nlohmann::json& v = j["validation"];
  ASSERT_GE(v["conflicts"].get<int>(), 1);
  ASSERT_EQ(v["pairs"].size(), v["conflicts"].get<std::size_t>());
  std::set<int> ids;
  for (const auto& a : j["agents"]) ids.insert(a["id"].get<int>());
  for (const auto& p : v["pairs"]) {
    EXPECT_TRUE(ids.count(p["agents"][0].get<int>()) && ids.count(p["agents"][1].get<int>())) << p;
    EXPECT_GE(p["first_contact"].get<double>(), 0.0);
    EXPECT_GT(p["depth"].get<double>(), 0.0);
  }
  EXPECT_EQ(v["obstacle_hits"].get<std::size_t>(), v["obstacles"].size());
  // The file is still a plan: the validator reads it and refuses it too.
  EXPECT_EQ(taut("validate " + plan + " --map " + kMap).code, 11);
  // taut bench records such a run's stats.
  const std::string csv = tmp("k.csv");
  ASSERT_EQ(taut("bench" + kInstance + " --agents 8 --config " + config + " --out " + csv).code, 0);
  const std::vector<Row> rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("status"), "invalid");
  EXPECT_EQ(rows[0].at("exit_code"), "11");
  EXPECT_EQ(rows[0].at("conflicts_remaining"), std::to_string(v["conflicts"].get<int>()));
  EXPECT_EQ(std::stod(rows[0].at("makespan")), j["stats"]["makespan"].get<double>());
}

TEST(BenchInput, BadSweepFilesNameFileLineAndColumn) {
  taut::test_support::TempDir dir("taut_bench_input");
  const std::string f = dir.write("s.toml", "[sweep]\nconfigs = [\"raw\"]\nagents = [2, -3]\n");
  CliRun r = taut("bench " + f + " --dry-run");
  EXPECT_EQ(r.code, 31) << r.output;
  EXPECT_NE(r.output.find(f + ":3:"), std::string::npos) << r.output;
  const std::string g = dir.write("g.toml", "[sweep]\nconfigs = [\"raw\"]\nagents = [2]\n[[instances]]\nmap = "
                                            "\"nowhere.map\"\nscens = [\"x.scen\"]\n");
  r = taut("bench " + g + " --dry-run");
  EXPECT_EQ(r.code, 30) << r.output;
  EXPECT_NE(r.output.find("nowhere.map: no such map file"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

// A sweep file names its maps and scenarios by file name; --data says where
// they are (default: the bundled maps/), whatever folder the sweep file is in.
TEST(BenchInput, ASweepNamingMapsByFileNameResolvesThemUnderTheDataFolder) {
  taut::test_support::TempDir dir("taut_bench_data");
  const fs::path data = dir.path() / "data";
  fs::create_directories(data);
  // 7 columns x 3 rows, one wall cell; two agents crossing it.
  std::ofstream(data / "strip.map") << "type octile\nheight 3\nwidth 7\nmap\n.......\n...@...\n.......\n";
  std::ofstream(data / "strip-random-1.scen") << "version 1\n0\tstrip.map\t7\t3\t0\t0\t6\t2\t6.8\n"
                                                 "0\tstrip.map\t7\t3\t6\t0\t0\t2\t6.8\n";
  const std::string sweep = dir.write("s.toml", "[sweep]\nconfigs = [\"raw\"]\nagents = [2]\n[[instances]]\n"
                                                "map = \"strip.map\"\nscens = [\"strip-random-1.scen\"]\n");
  const std::string csv = dir.file("r.csv");
  CliRun r = taut("bench " + sweep + " --data " + data.string() + " --out " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<Row> rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("map"), "strip");
  EXPECT_EQ(rows[0].at("status"), "solved") << rows[0].at("message");
  // Without --data the names are looked up in the bundled maps/, not beside the sweep file.
  r = taut("bench " + sweep + " --dry-run");
  EXPECT_EQ(r.code, 30) << r.output;
  EXPECT_NE(r.output.find("maps/strip"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": no such "), std::string::npos) << r.output;
  const std::string bundled = dir.write("b.toml", "[sweep]\nconfigs = [\"raw\"]\nagents = [2]\n[[instances]]\n"
                                                  "map = \"random-32-32-20.map\"\n"
                                                  "scens = [\"random-32-32-20-random-1.scen\"]\n");
  r = taut("bench " + bundled + " --dry-run");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("random-32-32-20-random-1 2 agents raw seed 0"), std::string::npos) << r.output;
  // --data is for sweep files only.
  EXPECT_EQ(taut("bench" + kInstance + " --agents 2 --data " + data.string() + " --dry-run").code, 33);
}

// The shipped sweeps name their maps and scenarios under --data, never by a
// path that leaves it (the benchmark is downloaded, not beside the repository).
TEST(BenchInput, TheShippedSweepsLookForTheirFilesInTheDataFolder) {
  taut::test_support::TempDir dir("taut_bench_shipped");
  for (const char* sweep : {"configs/bench/paper.toml", "configs/bench/generator_sweep.toml"}) {
    const CliRun r = taut(std::string("bench ") + sweep + " --data " + dir.path().string() + " --dry-run");
    EXPECT_EQ(r.code, 30) << sweep << ": " << r.output;
    const std::size_t at = r.output.find(": no such ");
    ASSERT_NE(at, std::string::npos) << sweep << ": " << r.output;
    const std::size_t from = r.output.rfind(' ', at) == std::string::npos ? 0 : r.output.rfind(' ', at) + 1;
    const fs::path missing = r.output.substr(from, at - from);
    EXPECT_EQ(missing.parent_path(), dir.path()) << sweep << ": " << r.output;
  }
}

// The report's cells from a fixture CSV: medians and counts recomputed here.
TEST(Report, TablesHoldTheMediansOverScenariosAndTheSolvedCounts) {
  taut::test_support::TempDir dir("taut_report");
  const std::string header =
      "map,scenario,agents,config,seed,status,exit_code,solved,makespan,sum_of_costs,length,raw_length,"
      "lower_bound,length_over_lower_bound,reduction,intersections_introduced,conflicts_found,"
      "conflicts_remaining,solve_ms,stage_ms,total_ms,wall_ms,peak_rss_mb,message\n";
  // solve_ms, length, raw_length, lower bound (smooth_lb), intersections: varied per scenario.
  struct Spec { const char* config; const char* status; double solve, length, raw, lb, inter; };
  std::vector<std::vector<Spec>> by_scen{
      {{"default", "solved", 1200, 900, 1000, 0, -1}, {"raw", "solved", 1000, 1000, 0, 0, -1},
       {"smooth_lb", "invalid", 1100, 880, 1000, 800, 3}, {"naive_pull", "invalid", 1050, 850, 1000, 0, 40}},
      {{"default", "solved", 3000, 1800, 2000, 0, -1}, {"raw", "solved", 2500, 2000, 0, 0, -1},
       {"smooth_lb", "solved", 2600, 1790, 2000, 1500, 0}, {"naive_pull", "invalid", 2550, 1700, 2000, 0, 75}},
      {{"default", "time_limit", 0, 0, 0, 0, -1}, {"raw", "solved", 700, 3000, 0, 0, -1},
       {"smooth_lb", "solved", 800, 2950, 3000, 2400, 1}, {"naive_pull", "invalid", 750, 2900, 3000, 0, 12}},
      {{"default", "solved", 2000, 3800, 4000, 0, -1}, {"raw", "crashed", 0, 0, 0, 0, -1},
       {"smooth_lb", "invalid", 2100, 3700, 4000, 3000, 9}, {"naive_pull", "invalid", 2050, 3600, 4000, 0, 20}}};
  std::string csv = header;
  for (std::size_t s = 0; s < by_scen.size(); ++s)
    for (const Spec& sp : by_scen[s]) {
      const bool plan = std::string(sp.status) == "solved" || std::string(sp.status) == "invalid";
      auto num = [&](double v) { return plan && v > 0 ? std::to_string(v) : std::string(); };
      csv += "M,M-random-" + std::to_string(s + 1) + ",50," + sp.config + ",0," + sp.status + ",," +
             (std::string(sp.status) == "solved" ? "1" : "0") + ",10,100," + num(sp.length) + "," + num(sp.raw) +
             "," + num(sp.lb) + ",," + (sp.raw > 0 && plan ? std::to_string((sp.raw - sp.length) / sp.raw) : "") +
             "," + (sp.inter >= 0 && plan ? std::to_string(sp.inter) : "") + ",,," + num(sp.solve) +
             ",generator=1;validate=1," + num(sp.solve) + ",1,1,\n";
    }
  const std::string in = dir.write("results.csv", csv);
  const CliRun r = taut("report " + in + " --no-plots --out " + dir.file("rep"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string md = slurp(dir.file("rep/README.md"));
  // The independent side: median over the runs that wrote a plan.
  auto med = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
  };
  auto values = [&](const std::string& config, auto field) {
    std::vector<double> v;
    int solved = 0, runs = 0;
    for (const auto& scen : by_scen)
      for (const Spec& sp : scen)
        if (sp.config == config) {
          ++runs;
          solved += std::string(sp.status) == "solved";
          if (std::string(sp.status) == "solved" || std::string(sp.status) == "invalid") v.push_back(field(sp));
        }
    return std::make_tuple(med(v), solved, runs);
  };
  // Cell j of the "| M | 50 |" row of the table under `title`: "value unit (s/n)".
  auto cell = [&](const std::string& title, std::size_t j) {
    const std::size_t at = md.find("## " + title);
    EXPECT_NE(at, std::string::npos) << title;
    const std::size_t row = md.find("| M | 50 |", at);
    const std::string line = md.substr(row, md.find('\n', row) - row);
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '|');) cells.push_back(c);
    return cells.at(3 + j);  // "", " M ", " 50 ", then the columns
  };
  auto expect_cell = [&](const std::string& title, std::size_t j, std::tuple<double, int, int> want) {
    const std::string c = cell(title, j);
    const double got = std::stod(c);
    EXPECT_NEAR(got, std::get<0>(want), 0.006 * std::fabs(std::get<0>(want)) + 1e-9) << title << ": " << c;
    const std::string count = "(" + std::to_string(std::get<1>(want)) + "/" + std::to_string(std::get<2>(want)) + ")";
    EXPECT_NE(c.find(count), std::string::npos) << title << ": " << c << " want " << count;
  };
  expect_cell("Table 1", 0, values("default", [](const Spec& s) { return s.solve / 1000; }));
  expect_cell("Table 2", 0, values("smooth_lb", [](const Spec& s) { return s.lb; }));
  expect_cell("Table 2", 1, values("default", [](const Spec& s) { return s.length; }));
  expect_cell("Table 3", 0, values("raw", [](const Spec& s) { return s.solve / 1000; }));
  expect_cell("Table 4", 0, values("smooth_lb", [](const Spec& s) { return s.inter; }));
  expect_cell("Table 4", 2, values("naive_pull", [](const Spec& s) { return s.inter; }));
  expect_cell("Table 5", 0, values("default", [](const Spec& s) { return 100 * (s.raw - s.length) / s.raw; }));
  // length / lower bound of default: the bound lent by smooth_lb's row of the same scenario.
  std::vector<double> ratio;
  for (const auto& scen : by_scen)
    if (std::string(scen[0].status) == "solved") ratio.push_back(scen[0].length / scen[2].lb);
  expect_cell("Table 2", 3, {med(ratio), 3, 4});
}

}  // namespace
