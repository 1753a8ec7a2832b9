// The ABI rule (taut/runtime/module_check.hpp) and `taut plugins --check`:
// which fingerprint differences refuse a module, which are only noted, and
// what the command prints and returns.
#include <gtest/gtest.h>

#include <string>

#include "common/cli_run.hpp"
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

}  // namespace
}  // namespace taut
