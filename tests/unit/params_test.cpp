// Params' range-checked reads: the full 64-bit (or double) value is checked
// before a caller narrows it, and NaN and infinities never pass.
#include "taut/plugin/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "taut/core/status.hpp"

namespace taut {
namespace {

// The ConfigError that `read` throws: "file:line:col: <key>: ...".
template <class F>
std::string config_error(F&& read) {
  try {
    read();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::ConfigError) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(ParamsRange, IntegersAreCheckedOnTheirFullWidth) {
  // 2^32 + 7 narrows to 7, inside [1, 100]: the check must see the 64-bit value.
  const Params p = Params::from_toml("a = 4294967303\nb = 7\n", "t.toml");
  EXPECT_EQ(config_error([&] { p.get_int("a", 1, 1, 100); }), "t.toml:1:1: params.a: must be in [1, 100]");
  EXPECT_EQ(p.get_int("b", 1, 1, 100), 7);
  EXPECT_EQ(p.get_int("absent", 5, 1, 100), 5);
  EXPECT_EQ(config_error([&] { p.get_int("b", 1, 8, 9, "must be 8 or 9"); }), "t.toml:2:1: params.b: must be 8 or 9");
}

TEST(ParamsRange, DoublesMustBeFiniteAndInRange) {
  const Params p = Params::from_toml("inf = inf\nninf = -inf\nnan = nan\nbig = 1e300\nneg = -0.5\nok = 2.5\nint = 3\n",
                                     "d.toml");
  for (const char* key : {"inf", "ninf", "nan", "big", "neg"})
    EXPECT_NE(config_error([&] { p.get_double(key, 1.0, 0.0, 1e6); }).find(std::string(key) + ": must be in [0, "),
              std::string::npos);
  EXPECT_EQ(p.get_double("ok", 1.0, 0.0, 1e6), 2.5);
  EXPECT_EQ(p.get_double("int", 1.0, 0.0, 1e6), 3.0);
  // An infinite bound does not let an infinite value through.
  EXPECT_NE(config_error([&] { p.get_double("inf", 1.0, 0.0, HUGE_VAL); }).find("d.toml:1:1: params.inf"),
            std::string::npos);
}

}  // namespace
}  // namespace taut
