// taut bench and taut report on bad flags, bad numbers, bad folders and full
// disks: one true line each, a banded exit code (never 39), no partial output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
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

const std::string kInstance = " --map maps/random-32-32-20.map --scen maps/random-32-32-20-random-1.scen";

std::size_t lines_of(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

void expect_one_line(const CliRun& r, int code, const std::string& says) {
  EXPECT_EQ(r.code, code) << r.output;
  EXPECT_TRUE(contains(r.output, says)) << r.output << "\nwanted: " << says;
  EXPECT_EQ(lines_of(r.output), 1u) << r.output;
}

const std::string kHeader =
    "map,scenario,agents,config,seed,status,exit_code,solved,makespan,sum_of_costs,length,raw_length,"
    "lower_bound,length_over_lower_bound,reduction,intersections_introduced,conflicts_found,"
    "conflicts_remaining,solve_ms,stage_ms,total_ms,wall_ms,peak_rss_mb,message\n";

// One results row: a solved run of `config` on scenario `scen` with these times.
std::string row(const std::string& config, int scen, const std::string& solve_ms, double length,
                const std::string& stages = "generator=1") {
  std::ostringstream os;
  os << "M,M-" << scen << ",20," << config << ",0,solved,0,1,10,100," << length << "," << length + 100
     << ",,,0.1,,,0," << solve_ms << "," << stages << ",1,2,3,\n";
  return os.str();
}

TEST(BenchErrors, BadFlagsAreUsageErrorsNamingTheValue) {
  TempDir dir("taut_bench_errors");
  const std::string base = "bench" + kInstance + " --config raw --out " + dir.file("r.csv");
  expect_one_line(taut(base + " --agents 2,-5"), 33, "--agents -5");
  expect_one_line(taut(base + " --agents 2 --jobs 0"), 33, "--jobs 0");
  for (const std::string v : {"nan", "-1", "0", "inf", "1e300"}) {
    expect_one_line(taut(base + " --agents 2 --time-limit " + v), 33, "--time-limit " + (v == "1e300" ? "1e+300" : v));
    expect_one_line(taut(base + " --agents 2 --kill-after " + v), 33, "--kill-after " + (v == "1e300" ? "1e+300" : v));
  }
  EXPECT_FALSE(fs::exists(dir.file("r.csv")));
}

TEST(BenchErrors, BadSweepNumbersAreConfigErrorsWithLineAndColumn) {
  TempDir dir("taut_bench_errors");
  for (const std::string v : {"inf", "nan", "-inf", "0.0", "-2.5", "2e6"}) {
    const std::string f = dir.write("t.toml", "[sweep]\nconfigs = [\"raw\"]\nagents = [2]\ntime_limit = " + v + "\n");
    expect_one_line(taut("bench " + f + " --dry-run"), 31, f + ":4:14: sweep.time_limit");
  }
  // Past an int: refused on its full value, not cut to a row with agents 0.
  const std::string f = dir.write("a.toml", "[sweep]\nconfigs = [\"raw\"]\nagents = [2, 4294967296]\n");
  expect_one_line(taut("bench " + f + " --dry-run"), 31, f + ":3:14: agents");
  const std::string g = dir.write("g.toml", "[sweep]\nconfigs = [\"raw\"]\n[[instances]]\nmap = \"m.map\"\n"
                                            "scens = [\"m.scen\"]\nagents = [4294967297]\n");
  expect_one_line(taut("bench " + g + " --dry-run"), 31, g + ":6:11: agents");
  // Runs at a time: narrowed to an int, 4294967297 was one job.
  const std::string j = dir.write("j.toml", "[sweep]\nconfigs = [\"raw\"]\nagents = [2]\njobs = 4294967297\n");
  expect_one_line(taut("bench " + j + " --dry-run"), 31, j + ":4:8: sweep.jobs");
}

TEST(BenchErrors, PlansFolderThatIsAFileOrCannotBeMade) {
  TempDir dir("taut_bench_errors");
  const std::string file = dir.write("plans", "a file\n");
  const std::string base = "bench" + kInstance + " --agents 2 --config raw --out " + dir.file("r.csv");
  expect_one_line(taut(base + " --plans " + file), 33, "--plans " + file + ": not a folder");
  expect_one_line(taut(base + " --plans " + file + "/sub"), 30, "--plans " + file + "/sub: cannot make the folder");
  EXPECT_FALSE(fs::exists(dir.file("r.csv")));
  EXPECT_EQ(slurp(file), "a file\n");
}

TEST(BenchErrors, AFullDiskSaysSo) {
  TempDir dir("taut_bench_errors");
  fs::create_symlink("/dev/full", dir.path() / "full.csv");
  const CliRun r = taut("bench" + kInstance + " --agents 2 --config raw --out " + dir.file("full.csv"));
  expect_one_line(r, 30, dir.file("full.csv") + ": cannot write: No space left on device");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir.file("full.csv"))));
}

TEST(BenchErrors, OutIsNoInputAndMergeTakesFiles) {
  TempDir dir("taut_bench_errors");
  const std::string scen = dir.file("s.scen");
  fs::copy_file("maps/random-32-32-20-random-1.scen", scen);
  const std::string before = slurp(scen);
  expect_one_line(taut("bench --map maps/random-32-32-20.map --scen " + scen + " --agents 2 --config raw --out " + scen),
                  33, "would overwrite an input, scenario " + scen);
  EXPECT_EQ(slurp(scen), before);
  fs::create_directories(dir.path() / "shards");
  expect_one_line(taut("bench --merge " + dir.file("shards") + " --out " + dir.file("all.csv")), 30,
                  dir.file("shards") + ": is a folder");
  EXPECT_FALSE(fs::exists(dir.file("all.csv")));
}

TEST(ReportErrors, NonFiniteOrNegativeTimesAreRefusedNamingTheRecord) {
  TempDir dir("taut_report_errors");
  const std::vector<std::pair<std::string, std::string>> bad{
      {row("raw", 1, "12", 900) + row("raw", 2, "nan", 910), "record 3: solve_ms 'nan'"},
      {row("raw", 1, "inf", 900), "record 2: solve_ms 'inf'"},
      {row("raw", 1, "-4", 900), "record 2: solve_ms '-4'"},
      {row("raw", 1, "12", 900, "generator=1;smoother=-0.5"), "record 2: stage_ms smoother '-0.5'"},
      {row("raw", 1, "12", 900, "generator=nan"), "record 2: stage_ms generator 'nan'"}};
  for (const auto& [rows, says] : bad) {
    const std::string csv = dir.write("r.csv", kHeader + rows);
    const CliRun r = taut("report " + csv + " --out " + dir.file("rep"));
    expect_one_line(r, 30, csv + ": " + says);
    EXPECT_FALSE(contains(r.output, "Traceback")) << r.output;
    EXPECT_FALSE(fs::exists(dir.file("rep")));
  }
}

TEST(ReportErrors, OutMustBeAFolderThatCanBeMade) {
  TempDir dir("taut_report_errors");
  const std::string csv = dir.write("r.csv", kHeader + row("raw", 1, "12", 900));
  const std::string file = dir.write("file", "x");
  expect_one_line(taut("report " + csv + " --no-plots --out " + file), 33, "--out " + file + " is a file");
  expect_one_line(taut("report " + csv + " --no-plots --out " + file + "/sub"), 30,
                  "--out " + file + "/sub: cannot make the folder");
  EXPECT_EQ(slurp(file), "x");
}

TEST(ReportErrors, AFullDiskFailsWithTheTrueReasonAndLeavesNoPartialFile) {
  TempDir dir("taut_report_errors");
  const std::string csv = dir.write("r.csv", kHeader + row("raw", 1, "12", 900) + row("raw", 2, "15", 950));
  fs::create_directories(dir.path() / "rep");
  fs::create_symlink("/dev/full", dir.path() / "rep" / "README.md");
  const CliRun r = taut("report " + csv + " --no-plots --out " + dir.file("rep"));
  expect_one_line(r, 30, "README.md: cannot write: No space left on device");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path() / "rep")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"README.md", "medians.csv"}));  // the link, and a whole file
  // A plot on a full disk (when matplotlib is there to draw it): the plot named, not matplotlib blamed.
  if (taut::test_support::run_command("/usr/bin/python3 -c 'import matplotlib'").code != 0) return;
  fs::remove(dir.path() / "rep" / "README.md");
  fs::create_symlink("/dev/full", dir.path() / "rep" / "time_vs_agents.svg");
  const CliRun p = taut("report " + csv + " --out " + dir.file("rep"));
  expect_one_line(p, 30, "time_vs_agents.svg: cannot write: No space left on device");
  EXPECT_FALSE(contains(p.output, "matplotlib")) << p.output;
  for (const auto& e : fs::directory_iterator(dir.path() / "rep"))
    EXPECT_NE(e.path().filename().string().find(".tmp."), 0u) << e.path();
  EXPECT_FALSE(fs::exists(dir.path() / "rep" / "README.md"));
}

TEST(ReportErrors, MissingMatplotlibIsAWarningThatSaysSo) {
  TempDir dir("taut_report_errors");
  const std::string csv = dir.write("r.csv", kHeader + row("raw", 1, "12", 900));
  // A python3 whose matplotlib cannot be imported.
  fs::create_directories(dir.path() / "nompl");
  dir.write("nompl/matplotlib.py", "raise ImportError('no matplotlib in this test')\n");
  const std::string python = dir.write("python", "#!/bin/sh\nPYTHONPATH='" + dir.file("nompl") +
                                                     "' exec /usr/bin/python3 \"$@\"\n");
  fs::permissions(python, fs::perms::owner_all);
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const CliRun r = taut::test_support::run_command("TAUT_PYTHON='" + python + "' " + TAUT_CLI + " report " + csv +
                                                   " --out " + dir.file("rep"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "cannot import matplotlib (no matplotlib in this test)")) << r.output;
  EXPECT_TRUE(fs::exists(dir.file("rep/README.md")));
}

TEST(ReportErrors, ATautPythonThatIsNoPythonIsAWarningNotAnInternalError) {
  TempDir dir("taut_report_errors");
  const std::string csv = dir.write("r.csv", kHeader + row("raw", 1, "12", 900));
  for (const std::string program : {"/bin/false", "/bin/true"}) {
    fs::remove_all(dir.path() / "rep");
    const CliRun r = taut::test_support::run_command("TAUT_PYTHON=" + program + " " + TAUT_CLI + " report " + csv +
                                                     " --out " + dir.file("rep"));
    if (program == std::string("/bin/false")) {
      EXPECT_EQ(r.code, 0) << r.output;
      EXPECT_TRUE(contains(r.output, "TAUT_PYTHON=/bin/false could not run")) << r.output;
    } else {
      EXPECT_EQ(r.code, 0) << r.output;  // runs, writes nothing: tables only
    }
    EXPECT_TRUE(fs::exists(dir.file("rep/README.md"))) << program;
    EXPECT_TRUE(fs::exists(dir.file("rep/medians.csv"))) << program;
  }
}

// The cell under `column` in the "| M | 20 |" row of the table after `title`.
std::string cell_of(const std::string& md, const std::string& title, const std::string& column) {
  const std::size_t at = md.find("## " + title);
  if (at == std::string::npos) return "no table " + title;
  const std::size_t head = md.find("| map |", at), rowat = md.find("| M | 20 |", at);
  auto cells = [&](std::size_t from) {
    std::vector<std::string> out;
    std::stringstream ss(md.substr(from, md.find('\n', from) - from));
    for (std::string c; std::getline(ss, c, '|');) out.push_back(c);
    return out;
  };
  const std::vector<std::string> names = cells(head), values = cells(rowat);
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (names[i] == " " + column + " ") return values[i];
  return "no column " + column;
}

TEST(ReportTables, CoverEveryConfigInTheResultsNotOnlyThePapersNames) {
  TempDir dir("taut_report_errors");
  const std::map<std::string, std::vector<double>> solve_ms{
      {"exact_smooth", {1200, 1800, 3000}}, {"raw", {100, 300, 200}}, {"pibt4", {700, 500, 900}}};
  std::string csv = kHeader;
  for (const auto& [config, times] : solve_ms)
    for (std::size_t s = 0; s < times.size(); ++s)
      csv += row(config, int(s) + 1, std::to_string(times[s]), 1000.0 + 10.0 * double(s) + double(config.size()));
  const CliRun r = taut("report " + dir.write("r.csv", csv) + " --no-plots --out " + dir.file("rep"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string md = slurp(dir.file("rep/README.md"));
  for (const auto& [config, times] : solve_ms) {
    std::vector<double> v = times;
    std::sort(v.begin(), v.end());
    const std::string c = cell_of(md, "Table 1", "solve time " + config);
    EXPECT_NEAR(std::strtod(c.c_str(), nullptr), v[1] / 1000.0, 0.006 * v[1] / 1000.0) << config << ": " << c;
    EXPECT_TRUE(contains(c, "(3/3)")) << c;
    const std::string len = cell_of(md, "Table 2", "arclength " + config);
    EXPECT_NEAR(std::strtod(len.c_str(), nullptr), 1010.0 + double(config.size()), 0.05) << config << ": " << len;
  }
  EXPECT_FALSE(contains(md, "_No runs")) << md;
}

}  // namespace
