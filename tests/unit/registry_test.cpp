// The plugin registry against real shared objects: good, wrong ABI, wrong
// build, no descriptor, missing symbol, throwing constructor, a module whose
// initialiser exits (never opened by a scan), an outside module taking a
// bundled type. Broken files: module_file_test.cpp.
#include "taut/runtime/registry.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <sstream>

#include "common/io_helpers.hpp"
#include "common/mock_modules.hpp"
#include "taut/plugin/configuration_generator.hpp"
#include "taut/plugin/descriptor.hpp"

namespace {

const auto& mock = taut::test_support::mock_module;
const auto& hostile = taut::test_support::hostile_module;
using taut::test_support::copy_into;
using taut::test_support::reason_for;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Registry, LoadsAGoodPluginAndCreatesInstances) {
  taut::Registry r;
  ASSERT_TRUE(r.load(mock("mock_good")));
  const taut::PluginInfo* info = r.find("mock_line");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->kind, taut::PluginKind::Generator);
  EXPECT_EQ(info->abi_version, taut::kPluginAbiVersion);
  EXPECT_NE(info->file.find("taut_mock_good.so"), std::string::npos);
  auto gen = r.create<taut::ConfigurationGenerator>("mock_line");
  ASSERT_NE(gen, nullptr);
  EXPECT_TRUE(gen->configure(taut::Params()).ok());
}

TEST(Registry, InstanceKeepsItsLibraryAliveAfterTheRegistryIsGone) {
  std::shared_ptr<taut::ConfigurationGenerator> gen;
  {
    taut::Registry r;
    ASSERT_TRUE(r.load(mock("mock_good")));
    gen = r.create<taut::ConfigurationGenerator>("mock_line");
  }
  // Calling into the plugin's code after the registry died must work.
  taut::Grid g(4, 3);
  taut::Query q;
  q.agents = {{0, 0.35}};
  q.starts = {g.id(0, 0)};
  q.goals = {g.id(3, 2)};
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(gen->generate({g, q}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_EQ(plan.steps(), 5);
  EXPECT_EQ(plan.configs.back()[0], g.id(3, 2));
}

TEST(Registry, RefusesAWrongAbiVersion) {
  taut::Registry r;
  EXPECT_FALSE(r.load(mock("mock_bad_abi")));
  EXPECT_FALSE(r.has("mock_bad_abi"));
  EXPECT_NE(reason_for(r, "mock_bad_abi").find("ABI " + std::to_string(taut::kPluginAbiVersion + 100)), std::string::npos) << reason_for(r, "bad_abi");
}

TEST(Registry, RefusesAForeignBuildFingerprint) {
  taut::Registry r;
  EXPECT_FALSE(r.load(mock("mock_bad_fingerprint")));
  EXPECT_NE(reason_for(r, "mock_bad_fingerprint").find("some-other-compiler"), std::string::npos);
}

TEST(Registry, RefusesAModuleWithoutDescriptor) {
  taut::Registry r;
  EXPECT_FALSE(r.load(mock("mock_no_descriptor")));
  EXPECT_NE(reason_for(r, "mock_no_descriptor").find("taut_plugin_descriptor"), std::string::npos);
}

TEST(Registry, RefusesAModuleWithAMissingSymbolAtLoadTime) {
  taut::Registry r;
  EXPECT_FALSE(r.load(mock("mock_missing_symbol")));
  EXPECT_NE(reason_for(r, "mock_missing_symbol").find("function_defined_nowhere"), std::string::npos)
      << reason_for(r, "mock_missing_symbol");
}

TEST(Registry, RefusesAMissingFile) {
  taut::Registry r;
  EXPECT_FALSE(r.load(mock("does_not_exist")));
  EXPECT_NE(reason_for(r, "does_not_exist").find("cannot be loaded"), std::string::npos);
}

TEST(Registry, ThrowingConstructorBecomesAPluginError) {
  taut::Registry r;
  ASSERT_TRUE(r.load(mock("mock_throw_create")));
  try {
    r.create("mock_throw_create", taut::PluginKind::Generator);
    FAIL() << "expected an error";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::PluginError);
    EXPECT_NE(std::string(e.what()).find("mock constructor failure"), std::string::npos);
  }
}

TEST(Registry, UnknownTypeAndWrongKindAreClearErrors) {
  taut::Registry r;
  r.load(mock("mock_good"));
  r.load(mock("mock_bad_abi"));
  try {
    r.create("pibt9", taut::PluginKind::Generator);
    FAIL();
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::PluginError);
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown plugin type 'pibt9'"), std::string::npos) << m;
    EXPECT_NE(m.find("mock_line"), std::string::npos) << m;
    EXPECT_NE(m.find("refused"), std::string::npos) << m;
  }
  EXPECT_THROW(r.create("mock_line", taut::PluginKind::Smoother), taut::Error);
}

TEST(Registry, ScanFindsModulesOnTheSearchPathAndBuiltIns) {
  taut::Registry r;
  EXPECT_TRUE(r.has("movingai"));  // built in
  r.add_search_path(TAUT_MOCK_PLUGIN_DIR);
  r.scan();
  EXPECT_TRUE(r.has("mock_line"));
  EXPECT_TRUE(r.has("mock_throwing"));
  EXPECT_FALSE(r.has("mock_bad_abi"));
  EXPECT_GE(r.broken().size(), 3u);  // ABI, fingerprint, no descriptor: seen in the files
  // Scanning again loads nothing twice.
  const auto broken = r.broken().size();
  r.scan();
  EXPECT_EQ(r.broken().size(), broken);
}

TEST(Registry, SearchPathHonoursTheEnvironment) {
  setenv("TAUT_PLUGIN_PATH", "/nonexistent/a:/nonexistent/b", 1);
  taut::Registry r;
  const auto path = r.search_path();
  unsetenv("TAUT_PLUGIN_PATH");
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path[0], "/nonexistent/a");
  EXPECT_EQ(path[1], "/nonexistent/b");
  EXPECT_EQ(path.back(), taut::default_plugin_dir());
}

// Two modules naming one type: the first found keeps it, the second is
// listed as refused with the reason, whichever order they were scanned in.
TEST(Registry, ADuplicatePluginTypeIsRefusedAndTheFirstKept) {
  const taut::test_support::TempDir dir("taut_registry");
  const std::string copy = dir.file("taut_mock_good_again.so");
  std::filesystem::copy_file(mock("mock_good"), copy);
  taut::Registry r;
  r.load(mock("mock_good"));
  r.load(copy);
  ASSERT_NE(r.find("mock_line"), nullptr);
  EXPECT_NE(r.find("mock_line")->file.find(std::string(TAUT_MOCK_PLUGIN_DIR)), std::string::npos);
  EXPECT_EQ(reason_for(r, "taut_mock_good_again.so"),
            "type 'mock_line' is already provided by " + mock("mock_good"));
  EXPECT_NE(r.create<taut::ConfigurationGenerator>("mock_line"), nullptr);
}

// scan() runs no module code: the module whose initialiser calls _exit(3)
// would end this test program if it were opened.
TEST(Registry, ScanIndexesWithoutRunningModuleCode) {
  const taut::test_support::TempDir dir("taut_registry");
  copy_into(dir, hostile("exit_on_load"), "taut_hostile_exit_on_load.so");
  copy_into(dir, mock("mock_good"), "taut_mock_good.so");
  copy_into(dir, mock("mock_missing_symbol"), "taut_mock_missing_symbol.so");
  taut::Registry r;
  r.add_search_path(dir.path());
  r.scan();
  const taut::PluginInfo* exits = r.find("hostile_exit");
  ASSERT_NE(exits, nullptr);
  EXPECT_EQ(exits->kind, taut::PluginKind::Generator);
  EXPECT_EQ(exits->summary, "ends the process when loaded");
  EXPECT_NE(r.create<taut::ConfigurationGenerator>("mock_line"), nullptr);
  // A missing symbol shows when the module is opened, as a plugin error.
  ASSERT_TRUE(r.has("mock_missing_symbol"));
  try {
    r.create("mock_missing_symbol", taut::PluginKind::Generator);
    FAIL() << "expected a plugin error";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::PluginError);
    EXPECT_NE(std::string(e.what()).find("was refused: cannot be loaded"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("function_defined_nowhere"), std::string::npos) << e.what();
  }
  EXPECT_NE(reason_for(r, "taut_mock_missing_symbol.so").find("function_defined_nowhere"), std::string::npos);
}

// An outside module opened is logged at info; one that takes a bundled type,
// once at warn however many instances are made.
TEST(Registry, OutsideModulesAreLoggedAndABundledTypeTakenIsWarnedOnce) {
  const taut::test_support::TempDir dir("taut_registry");
  const std::string outside = copy_into(dir, hostile("sipp"), "taut_my_sipp.so");
  std::ostringstream log;
  auto logger = std::make_shared<spdlog::logger>("plugins", std::make_shared<spdlog::sinks::ostream_sink_st>(log));
  logger->set_pattern("%l: %v");
  logger->set_level(spdlog::level::info);
  taut::Registry r;
  r.set_logger(logger);
  r.add_search_path(dir.path());
  r.scan();
  ASSERT_NE(r.find("sipp"), nullptr);
  EXPECT_EQ(r.find("sipp")->file, std::filesystem::weakly_canonical(outside).string());
  EXPECT_EQ(log.str(), "");  // indexing opens nothing
  for (int i = 0; i < 3; ++i) EXPECT_NE(r.create("sipp", taut::PluginKind::Resolver), nullptr);
  EXPECT_EQ(count(log.str(), "info: loaded plugin module " + r.find("sipp")->file), 1u) << log.str();
  EXPECT_EQ(count(log.str(), "warning: plugin module " + r.find("sipp")->file + " overrides the bundled type 'sipp' of " +
                                 std::string(TAUT_PLUGIN_DIR) + "/taut_sipp.so"),
            1u)
      << log.str();
  // A bundled module opened says nothing.
  std::ostringstream quiet;
  logger = std::make_shared<spdlog::logger>("plugins", std::make_shared<spdlog::sinks::ostream_sink_st>(quiet));
  logger->set_level(spdlog::level::info);
  taut::Registry bundled;
  bundled.set_logger(logger);
  bundled.scan();
  EXPECT_NE(bundled.create("sipp", taut::PluginKind::Resolver), nullptr);
  EXPECT_EQ(quiet.str(), "");
}

}  // namespace

