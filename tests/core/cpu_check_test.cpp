// The load-time CPU check (src/core/cpu_check.cpp): which features each x86-64 level needs, the
// test hook that pretends features are absent, and the message a program gives on a CPU that
// lacks the level the library was compiled for (instead of dying with SIGILL).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "selfmodel/core/cpu_check.hpp"
#include "selfmodel/core/error.hpp"
#include "support/app_runner.hpp"

using namespace selfmodel;

namespace {

// Sets SELFMODEL_CPU_CHECK_MASK for the scope (and for programs started within it).
struct MaskGuard {
  explicit MaskGuard(const char* mask) { ::setenv("SELFMODEL_CPU_CHECK_MASK", mask, 1); }
  ~MaskGuard() { ::unsetenv("SELFMODEL_CPU_CHECK_MASK"); }
};

bool is_level(const std::string& s) { return s == "x86-64-v2" || s == "x86-64-v3" || s == "x86-64-v4"; }

}  // namespace

TEST(CpuCheck, ThisCpuRunsTheCompiledLevel) {
  // The test is running, so the load-time check passed; the function must agree with it.
  EXPECT_TRUE(missing_cpu_features("x86-64").empty());
  const std::string isa = compiled_instruction_set();
  if (is_level(isa)) {
    const auto missing = missing_cpu_features(isa);
    EXPECT_TRUE(missing.empty()) << "compiled for " << isa << ", this CPU lacks " << missing.front();
  }
}

TEST(CpuCheck, MaskedFeaturesAreReportedMissing) {
  const MaskGuard mask("fma,avx2");
  auto missing = missing_cpu_features("x86-64-v3");
  std::sort(missing.begin(), missing.end());
  EXPECT_EQ(missing, (std::vector<std::string>{"avx2", "fma"}));
  // v2 does not need them.
  EXPECT_TRUE(missing_cpu_features("x86-64-v2").empty());
  // v4 includes v3's features.
  const auto v4 = missing_cpu_features("x86-64-v4");
  EXPECT_NE(std::find(v4.begin(), v4.end(), "avx2"), v4.end());
}

TEST(CpuCheck, UnknownLevelIsAConfigError) {
  try {
    missing_cpu_features("x86-64-v9");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("x86-64-v9"), std::string::npos) << e.what();
  }
}

TEST(CpuCheck, ProgramOnAnUnsuitableCpuExitsWithAClearMessage) {
  const std::string isa = compiled_instruction_set();
  const MaskGuard mask("avx2");
  const auto r = test_support::run_app_binary("selfmodel-info", "");
  if (isa == "x86-64-v3" || isa == "x86-64-v4") {
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("-march=" + isa), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("lacks: avx2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("SELFMODEL_ARCH"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << "the program ran past the check";
  } else {
    // native / baseline builds are not checked: the masked feature changes nothing.
    EXPECT_EQ(r.code, 0) << r.err;
  }
}
