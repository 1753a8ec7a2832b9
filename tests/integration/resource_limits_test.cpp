// Resource limits: a map or OctoMap whose declared size needs more memory than
// the limit (taut/io/memory_limit.hpp) is refused from its header, before the
// reader allocates for it, with one InputError line naming the file; the CLI
// exits 30. Every file here is a few bytes that declare a huge size.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <string>

#include "common/io_helpers.hpp"
#include "octree_file.hpp"
#include "taut/io/memory_limit.hpp"
#include "taut/io/movingai.hpp"

namespace taut {
namespace {

using test_support::contains;
using test_support::input_error;
using test_support::TempDir;

// Sets TAUT_MEMORY_LIMIT_MB for one test.
class LimitGuard {
 public:
  explicit LimitGuard(const char* mib) { ::setenv(kMemoryLimitVariable, mib, 1); }
  ~LimitGuard() { ::unsetenv(kMemoryLimitVariable); }
};

// 40000 x 40000 cells is 1526 MiB of grid; the rows are missing.
const std::string kBigMapHeader = "type octile\nheight 40000\nwidth 40000\nmap\n";

// A binary OctoMap whose header declares `size` nodes, with one inner root
// node holding one occupied leaf: 2 nodes in all.
std::string bt_file(const std::string& size, const std::string& res = "0.1") {
  return "# Octomap OcTree binary file\nid OcTree\nsize " + size + "\nres " + res + "\ndata\n" +
         std::string("\x01\x00", 2);
}

TEST(MemoryLimit, DefaultAndOverride) {
  ::unsetenv(kMemoryLimitVariable);
  EXPECT_EQ(memory_limit_bytes(), kDefaultMemoryLimitBytes);
  LimitGuard limit("300");
  EXPECT_EQ(memory_limit_bytes(), 300u << 20);
}

TEST(MemoryLimit, MalformedOverrideIsAConfigError) {
  for (const char* bad : {"0", "-5", "12x", "1e3", "99999999999999999999"}) {
    LimitGuard limit(bad);
    try {
      memory_limit_bytes();
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Code::ConfigError) << e.what();
      EXPECT_TRUE(contains(e.what(), kMemoryLimitVariable)) << e.what();
    }
  }
}

TEST(MemoryLimit, MapHeaderOverTheLimitIsRefusedAtTheHeader) {
  LimitGuard limit("1000");
  const std::string m = input_error([&] { parse_movingai_map(kBigMapHeader, "big.map"); });
  // Line 3 is the header's width: nothing after it was looked at.
  EXPECT_EQ(m, "big.map: a 40000x40000 map needs 1526 MiB, more than the memory limit of 1000 MiB "
               "(TAUT_MEMORY_LIMIT_MB)");
}

TEST(MemoryLimit, MapHeaderUnderTheLimitReachesTheRows) {
  LimitGuard limit("2000");
  const std::string m = input_error([&] { parse_movingai_map(kBigMapHeader, "big.map"); });
  EXPECT_EQ(m, "big.map:5: expected row 1 of 40000, file ends");
}

TEST(MemoryLimit, MapFileLargerThanTheLimitIsNotRead) {
  TempDir dir("taut_limits");
  const std::string path = dir.write("long.map", "type octile\nheight 1\nwidth 1\nmap\n.\n" + std::string(3 << 20, '\n'));
  {
    LimitGuard limit("2");
    const std::string m = input_error([&] { read_movingai_map(path); });
    EXPECT_EQ(m.rfind(path + ": the file's text needs 4 MiB, more than the memory limit of 2 MiB", 0), 0u) << m;
  }
  EXPECT_EQ(read_movingai_map(path).size(), 1u);  // the default limit reads it
}

TEST(MemoryLimit, OctreeDeclaringTooManyNodesIsRefused) {
  ::unsetenv(kMemoryLimitVariable);
  // 4e9 nodes at 112 bytes each: far over the default 16 GiB.
  const std::string m = input_error([&] { octomap_slice::parse_octree(bt_file("4000000000"), "huge.bt"); });
  EXPECT_EQ(m.rfind("huge.bt: an octree of 4000000000 nodes needs 427247 MiB", 0), 0u) << m;
  EXPECT_TRUE(contains(m, "more than the memory limit of 16384 MiB")) << m;
  {
    LimitGuard limit("1");  // 10,000 nodes need 1.07 MiB
    EXPECT_TRUE(contains(input_error([&] { octomap_slice::parse_octree(bt_file("10000"), "small.bt"); }),
                         "an octree of 10000 nodes needs 2 MiB, more than the memory limit of 1 MiB"));
  }
  // More than OctoMap's 32-bit count.
  EXPECT_TRUE(contains(input_error([&] { octomap_slice::parse_octree(bt_file("9223372036854775807"), "max.bt"); }),
                       "is not a node count"));
}

TEST(MemoryLimit, OctreeWhoseDataDisagreesWithItsHeaderIsRefused) {
  EXPECT_EQ(octomap_slice::parse_octree(bt_file("2"), "ok.bt").tree->size(), 2u);
  EXPECT_TRUE(contains(input_error([&] { octomap_slice::parse_octree(bt_file("1"), "lie.bt"); }),
                       "the header says 1 nodes, the data holds 2"));
}

TEST(MemoryLimit, OctreeDataNestedPastTheTreeDepthIsRefused) {
  // Every record's first child is inner: 2 million levels, on which
  // liboctomap's own reader overflows the stack (SIGSEGV).
  std::string bt = "# Octomap OcTree binary file\nid OcTree\nsize 100\nres 0.1\ndata\n";
  for (int i = 0; i < 2000000; ++i) bt += std::string("\x03\x00", 2);
  EXPECT_TRUE(contains(input_error([&] { octomap_slice::parse_octree(bt, "deep.bt"); }),
                       "nodes nest deeper than the tree's 16 levels"));
}

TEST(MemoryLimit, OctreeResolutionMustBeUsable) {
  for (const char* res : {"0", "-0.1", "nan", "inf", "1e-300", "0.1x"})
    EXPECT_TRUE(contains(input_error([&] { octomap_slice::parse_octree(bt_file("2", res), "res.bt"); }),
                         "is not in [0.0001, 10000] m"))
        << res;
}

struct CliRun {
  int code;
  std::string output;
};

CliRun taut_cli(const std::string& env, const std::string& args) {
  const std::string cmd = env + " '" + std::string(TAUT_CLI) + "' " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = ::pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(MemoryLimitCli, HugeMapExits30WithOneLineNamingTheFile) {
  TempDir dir("taut_limits");
  const std::string map = dir.write("big.map", kBigMapHeader);
  const std::string out = dir.file("plan.json");
  const CliRun r = taut_cli("TAUT_MEMORY_LIMIT_MB=1000", "plan --map '" + map + "' --random 2 --out '" + out + "'");
  EXPECT_EQ(r.code, 30) << r.output;
  EXPECT_TRUE(contains(r.output, map + ": a 40000x40000 map needs 1526 MiB")) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(MemoryLimitCli, HugeOctreeExits30WithOneLineNamingTheFile) {
  TempDir dir("taut_limits");
  const std::string bt = dir.write("huge.bt", bt_file("4000000000"));
  const std::string out = dir.file("slice.map");
  const CliRun r = taut_cli("", "slice --octomap '" + bt + "' --z-min 0 --z-max 1 --out '" + out + "'");
  EXPECT_EQ(r.code, 30) << r.output;
  EXPECT_TRUE(contains(r.output, bt + ": an octree of 4000000000 nodes needs")) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace taut
