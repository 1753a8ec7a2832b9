// The ABI rule (taut/runtime/module_check.hpp) and `taut plugins --check`:
// which fingerprint differences refuse a module, which are only noted, and
// what the command prints and returns; modules made broken here (truncated,
// of another machine) and hostile ones (an initialiser that exits, a
// descriptor pointing nowhere, escape codes) refused or shown safely; and a
// pipeline that opens only the modules of its stages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/cli_run.hpp"
#include "common/io_helpers.hpp"
#include "common/mock_modules.hpp"
#include "taut/runtime/module_check.hpp"

namespace taut {
namespace {

using test_support::run_taut;

// A descriptor as a module would carry it, with a given fingerprint.
PluginDescriptor descriptor(const char* fingerprint, std::uint32_t abi = kPluginAbiVersion) {
  return {abi, fingerprint, static_cast<int>(PluginKind::Resolver), "x", "test",
          []() -> Plugin* { return nullptr; }};
}

// This build's fingerprint with one field replaced.
std::string with_field(const std::string& key, const std::string& value) {
  std::string fp = TAUT_BUILD_FINGERPRINT;
  const std::size_t at = fp.find(key + "=");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t end = fp.find(' ', at);
  return fp.replace(at, (end == std::string::npos ? fp.size() : end) - at, key + "=" + value);
}

TEST(AbiRule, OwnFingerprintLoads) {
  const FingerprintCheck c = check_descriptor(descriptor(TAUT_BUILD_FINGERPRINT));
  EXPECT_EQ(c.refusal, "");
  EXPECT_TRUE(c.notes.empty());
}

TEST(AbiRule, AnotherCompilerOrStdLevelLoadsWithANote) {
  const std::string clang = with_field("compiler", "clang-14.0");
  const FingerprintCheck c = check_descriptor(descriptor(clang.c_str()));
  EXPECT_EQ(c.refusal, "");
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("Itanium C++ ABI"), std::string::npos) << c.notes[0];
  const std::string cxx23 = with_field("std", "202302");
  EXPECT_EQ(check_descriptor(descriptor(cxx23.c_str())).refusal, "");
}

TEST(AbiRule, WhatChangesTheBinaryInterfaceIsRefused) {
  const std::pair<const char*, const char*> breaking[] = {
      {"stdlib", "libc++"}, {"cxx11abi", "0"}, {"debug", "1"}, {"taut", "0.99"}};
  for (const auto& [key, value] : breaking) {
    const std::string fp = with_field(key, value);
    const std::string why = check_descriptor(descriptor(fp.c_str())).refusal;
    EXPECT_NE(why.find(std::string("built with ") + key + "=" + value), std::string::npos) << why;
    EXPECT_NE(why.find("must match"), std::string::npos) << why;
  }
}

TEST(AbiRule, AnotherSpdlogOrEigenIsRefused) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"spdlog", "0.9.0"}, {"eigen", "2.0.0"}}) {
    const std::string fp = with_field(key, value);
    const std::string why = check_descriptor(descriptor(fp.c_str())).refusal;
    EXPECT_NE(why.find("built with " + key + "=" + value), std::string::npos) << why;
    EXPECT_NE(why.find("must match"), std::string::npos) << why;
  }
}

TEST(AbiRule, AnotherAbiVersionNamesBoth) {
  const std::string why = check_descriptor(descriptor(TAUT_BUILD_FINGERPRINT, kPluginAbiVersion + 6)).refusal;
  EXPECT_NE(why.find("plugin ABI " + std::to_string(kPluginAbiVersion + 6)), std::string::npos) << why;
  EXPECT_NE(why.find("this taut has ABI " + std::to_string(kPluginAbiVersion)), std::string::npos) << why;
}

TEST(AbiRule, AnUnknownFingerprintFormatIsRefused) {
  const std::string why = check_descriptor(descriptor("taut-0.1.0 gcc-12 cxx202002 abi1")).refusal;
  EXPECT_NE(why.find("not in this taut's format"), std::string::npos) << why;
}

TEST(PluginsCheck, AShippedPluginLoads) {
  const auto r = run_taut(std::string("plugins --check ") + TAUT_PLUGIN_DIR + "/taut_sipp.so");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* field : {"kind:        resolver", "type:        sipp", "abi:         ", "fingerprint: taut=",
                            "verdict:     loads"})
    EXPECT_NE(r.output.find(field), std::string::npos) << field << "\n" << r.output;
}

TEST(PluginsCheck, AnotherAbiIsRefusedNamingBothVersions) {
  const auto r = run_taut(std::string("plugins --check ") + TAUT_MOCK_PLUGIN_DIR + "/taut_mock_bad_abi.so");
  EXPECT_EQ(r.code, 32) << r.output;
  EXPECT_NE(r.output.find("built for plugin ABI " + std::to_string(kPluginAbiVersion + 100) +
                          ", this taut has ABI " + std::to_string(kPluginAbiVersion)),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("not read further"), std::string::npos) << r.output;
}

TEST(PluginsCheck, NotAPluginOrMissingFileIsRefused) {
  auto r = run_taut(std::string("plugins --check ") + TAUT_MOCK_PLUGIN_DIR + "/taut_mock_no_descriptor.so");
  EXPECT_EQ(r.code, 32) << r.output;
  EXPECT_NE(r.output.find("no taut_plugin_descriptor symbol"), std::string::npos) << r.output;
  r = run_taut("plugins --check /nonexistent/taut_x.so");
  EXPECT_EQ(r.code, 32) << r.output;
  EXPECT_NE(r.output.find("cannot be loaded"), std::string::npos) << r.output;
}

const auto& hostile = taut::test_support::hostile_module;
using taut::test_support::copy_into;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(PluginsCheck, AnEmptyModuleNameIsAUsageError) {
  const auto r = run_taut("plugins --check ''");
  EXPECT_EQ(r.code, 33) << r.output;
  EXPECT_NE(r.output.find("--check needs a module file"), std::string::npos) << r.output;
}

// The check loads the module in a child: its exit is the verdict, not taut's.
TEST(PluginsCheck, AModuleWhoseInitialiserExitsIsRefused) {
  const auto r = run_taut("plugins --check " + hostile("exit_on_load"));
  EXPECT_EQ(r.code, 32) << r.output;
  EXPECT_NE(r.output.find("type:        hostile_exit"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("refused: loading it ended the process with exit status 3"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("verdict:     loads"), std::string::npos) << r.output;
}

TEST(PluginsCheck, ADescriptorPointingNowhereIsRefusedNotACrash) {
  const auto r = run_taut("plugins --check " + hostile("bad_pointer"));
  EXPECT_EQ(r.code, 32) << r.output;
  EXPECT_NE(r.output.find("refused: its descriptor's type_name points outside the module"), std::string::npos)
      << r.output;
}

// A cut copy and a copy for another machine, each refused by --check with the
// reason, and listed as refused by `taut plugins` (which exits 0).
TEST(PluginsCheck, TruncatedAndForeignModulesAreRefusedWithTheReason) {
  const test_support::TempDir dir("taut_plugins_check");
  const std::string good = std::string(TAUT_MOCK_PLUGIN_DIR) + "/taut_mock_good.so";
  const std::string cut = copy_into(dir, good, "taut_cut.so");
  std::filesystem::resize_file(cut, std::filesystem::file_size(good) * 2 / 3);
  const std::string arm = copy_into(dir, good, "taut_arm.so");
  {
    std::fstream f(arm, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(18);  // e_machine
    const char aarch64[2] = {static_cast<char>(183), 0};
    f.write(aarch64, 2);
  }
  auto r = run_taut("plugins --check " + cut);
  EXPECT_EQ(r.code, 32) << r.output;
  EXPECT_NE(r.output.find("refused: is truncated or corrupt"), std::string::npos) << r.output;
  r = run_taut("plugins --check " + arm);
  EXPECT_EQ(r.code, 32) << r.output;
  EXPECT_NE(r.output.find("refused: wrong architecture: built for aarch64"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("No such file"), std::string::npos) << r.output;
  r = run_taut("plugins --plugin-path " + dir.path().string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("refused " + cut + ": is truncated"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("refused " + arm + ": wrong architecture"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("resolver"), std::string::npos) << r.output;  // the bundled ones still listed
}

// Every row's cells start where the header's do; no control character of a
// module's summary reaches the terminal.
TEST(PluginsList, ColumnsAreAlignedAndControlCharactersEscaped) {
  const test_support::TempDir dir("taut_plugins_list");
  copy_into(dir, hostile("escapes"), "taut_hostile_escapes.so");
  const auto r = run_taut(std::string("plugins --plugin-path ") + TAUT_MOCK_PLUGIN_DIR + " --plugin-path " +
                          dir.path().string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char c : r.output)
    EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << "raw control byte " << int(c);
  EXPECT_NE(r.output.find("rings\\x07 the bell, \\x1b[2J clears the screen\\x9b"), std::string::npos)
      << r.output;
  std::istringstream in(r.output);
  std::string line, header;
  std::vector<std::size_t> starts;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("kind ", 0) == 0) {
      header = line;
      for (const char* col : {"type", "abi", "file", "summary"}) starts.push_back(line.find(col));
      continue;
    }
    if (header.empty() || line.rfind("refused ", 0) == 0 || line.rfind("(", 0) == 0) continue;
    ++rows;
    for (const std::size_t at : starts) {
      ASSERT_LT(at, line.size()) << line;
      EXPECT_EQ(line[at - 1], ' ') << "column at " << at << " in\n" << header << "\n" << line;
      EXPECT_NE(line[at], ' ') << "column at " << at << " in\n" << header << "\n" << line;
    }
  }
  EXPECT_GT(rows, 10) << r.output;  // the mocks, with types longer than any fixed width
}

// A plan opens the modules of its stages only: the module whose initialiser
// exits sits in the config's plugin folder unused. The outside module that
// takes the bundled resolver's type is logged at info and warned of once.
TEST(PipelinePlugins, APlanOpensOnlyTheModulesOfItsStages) {
  const test_support::TempDir dir("taut_pipeline_plugins");
  std::filesystem::create_directories(dir.path() / "plugins");
  copy_into(dir, hostile("exit_on_load"), "plugins/taut_hostile_exit_on_load.so");
  copy_into(dir, hostile("sipp"), "plugins/taut_outside_sipp.so");
  const std::string map = dir.write("wide.map", "type octile\nheight 4\nwidth 7\nmap\n.......\n.......\n.......\n.......\n");
  const std::string config = dir.write(
      "p.toml", "[pipeline]\nstages = [\"generator\", \"resolver\"]\nplugin_path = [\"plugins\"]\nlog_level = \"info\"\n"
                "[generator]\ntype = \"pibt8\"\n[resolver]\ntype = \"sipp\"\n");
  const auto r = run_taut("plan --map " + map + " --random 3 --seed 2 --config " + config + " --out " +
                          dir.file("plan.json"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("plan.json"))) << r.output;
  const std::string outside = std::filesystem::weakly_canonical(dir.path() / "plugins/taut_outside_sipp.so").string();
  EXPECT_EQ(count(r.output, "info: loaded plugin module " + outside + " (type 'sipp')"), 1u) << r.output;
  EXPECT_EQ(count(r.output, "warning: plugin module " + outside + " overrides the bundled type 'sipp'"), 1u)
      << r.output;
  EXPECT_EQ(r.output.find("taut_hostile_exit_on_load.so"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace taut
