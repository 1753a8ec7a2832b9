// Module files made broken here (truncated, of another machine, replaced
// after the scan) and hostile ones (a descriptor pointing nowhere, another
// spdlog): each refused by the registry with the reason, before dlopen could
// fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/io_helpers.hpp"
#include "common/mock_modules.hpp"
#include "taut/plugin/configuration_generator.hpp"
#include "taut/runtime/registry.hpp"

namespace {

const auto& mock = taut::test_support::mock_module;
const auto& hostile = taut::test_support::hostile_module;
using taut::test_support::copy_into;
using taut::test_support::reason_for;

// Every size at which a cut module used to fault inside dlopen (SIGBUS) or be
// misread: each is refused with the reason, and the registry goes on.
TEST(ModuleFile, ATruncatedModuleIsRefusedBeforeItIsOpened) {
  const taut::test_support::TempDir dir("taut_registry");
  const auto full = std::filesystem::file_size(mock("mock_good"));
  for (const std::uintmax_t size : {std::uintmax_t{0}, std::uintmax_t{3}, std::uintmax_t{40}, std::uintmax_t{64},
                                    std::uintmax_t{500}, full / 4, full / 2, full * 3 / 4, full - 1}) {
    const std::string cut = copy_into(dir, mock("mock_good"), "taut_cut_" + std::to_string(size) + ".so");
    std::filesystem::resize_file(cut, size);
    taut::Registry r;
    EXPECT_FALSE(r.load(cut)) << size;
    const std::string why = reason_for(r, "taut_cut_" + std::to_string(size) + ".so");
    EXPECT_TRUE(why.find("truncated") != std::string::npos || why.find("not an ELF file") != std::string::npos)
        << size << ": " << why;
  }
  // In a folder with a good module: that one still works.
  copy_into(dir, mock("mock_good"), "taut_mock_good.so");
  taut::Registry r;
  r.add_search_path(dir.path());
  r.scan();
  EXPECT_NE(r.create<taut::ConfigurationGenerator>("mock_line"), nullptr);
  EXPECT_NE(reason_for(r, "taut_cut_500.so").find("truncated"), std::string::npos) << reason_for(r, "cut_500");
}

TEST(ModuleFile, AModuleOfAnotherMachineSaysWrongArchitecture) {
  const taut::test_support::TempDir dir("taut_registry");
  const std::string arm = copy_into(dir, mock("mock_good"), "taut_arm.so");
  {
    std::fstream f(arm, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(18);  // e_machine, little-endian
    const char aarch64[2] = {static_cast<char>(183), 0};
    f.write(aarch64, 2);
  }
  taut::Registry r;
  EXPECT_FALSE(r.load(arm));
  const std::string why = reason_for(r, "taut_arm.so");
  EXPECT_NE(why.find("wrong architecture: built for aarch64 (e_machine 183)"), std::string::npos) << why;
}

TEST(ModuleFile, ADescriptorPointingOutsideTheModuleIsRefusedUnread) {
  taut::Registry r;
  EXPECT_FALSE(r.load(hostile("bad_pointer")));
  EXPECT_NE(reason_for(r, "bad_pointer").find("type_name points outside the module"), std::string::npos)
      << reason_for(r, "bad_pointer");
}

TEST(ModuleFile, AnotherSpdlogInTheFingerprintIsRefused) {
  taut::Registry r;
  EXPECT_FALSE(r.load(hostile("old_spdlog")));
  EXPECT_NE(reason_for(r, "old_spdlog").find("built with spdlog=0.9.0"), std::string::npos)
      << reason_for(r, "old_spdlog");
}

// A module replaced between the scan and its first use is not opened unchecked.
TEST(ModuleFile, AModuleReplacedAfterTheScanIsRefusedWhenUsed) {
  const taut::test_support::TempDir dir("taut_registry");
  const std::string file = copy_into(dir, mock("mock_good"), "taut_swapped.so");
  taut::Registry r;
  r.add_search_path(dir.path());
  r.scan();
  ASSERT_TRUE(r.has("mock_line"));
  std::filesystem::remove(file);
  copy_into(dir, mock("mock_throwing"), "taut_swapped.so");
  try {
    r.create("mock_line", taut::PluginKind::Generator);
    FAIL() << "expected a plugin error";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::PluginError);
    EXPECT_NE(std::string(e.what()).find("the file changed after it was read"), std::string::npos) << e.what();
  }
}

}  // namespace
