// The load-time CPU check. This file is compiled for baseline x86-64 (CMakeLists.txt) and uses
// no C++ library templates in the check itself: inline template code instantiated here could be
// replaced at link time by a copy from a file compiled for x86-64-v3, and the check must run on
// any x86-64 CPU. It runs as a priority-101 constructor, before the library's static objects.
#include "selfmodel/core/cpu_check.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

#include "selfmodel/core/error.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#define SELFMODEL_X86 1
#endif

namespace selfmodel {
namespace {

struct Feature {
  const char* name;
  int level;  // 1 = x86-64 baseline, 2, 3, 4 = x86-64-v2/v3/v4
};
// The x86-64 psABI's micro-architecture levels (baseline SSE2 is implied by x86-64 itself).
constexpr Feature kFeatures[] = {
    {"cx16", 2}, {"lahf_lm", 2}, {"popcnt", 2}, {"sse3", 2}, {"sse4_1", 2}, {"sse4_2", 2}, {"ssse3", 2},
    {"avx", 3}, {"avx2", 3}, {"bmi1", 3}, {"bmi2", 3}, {"f16c", 3}, {"fma", 3}, {"lzcnt", 3}, {"movbe", 3},
    {"osxsave", 3}, {"os_avx_state", 3},
    {"avx512f", 4}, {"avx512bw", 4}, {"avx512cd", 4}, {"avx512dq", 4}, {"avx512vl", 4}, {"os_avx512_state", 4},
};
constexpr int kNumFeatures = static_cast<int>(sizeof(kFeatures) / sizeof(kFeatures[0]));

// Whether the CPU (and OS, for the register-state entries) has feature `name`.
bool has_feature(const char* name) {
#ifdef SELFMODEL_X86
  unsigned a = 0, b = 0, c1 = 0, d = 0, b7 = 0, c7 = 0, ce = 0;
  __get_cpuid(1, &a, &b, &c1, &d);
  if (static_cast<unsigned>(__get_cpuid_max(0, nullptr)) >= 7u) __cpuid_count(7, 0, a, b7, c7, d);
  if (static_cast<unsigned>(__get_cpuid_max(0x80000000u, nullptr)) >= 0x80000001u) __get_cpuid(0x80000001u, &a, &b, &ce, &d);
  unsigned long long xcr0 = 0;
  if (c1 & (1u << 27)) {  // OSXSAVE: xgetbv is available
    unsigned lo = 0, hi = 0;
    __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
    xcr0 = (static_cast<unsigned long long>(hi) << 32) | lo;
  }
  struct Bit {
    const char* name;
    unsigned on;  // non-zero: present
  };
  const Bit bits[] = {
      {"cx16", (c1 >> 13) & 1},      {"lahf_lm", ce & 1},           {"popcnt", (c1 >> 23) & 1},
      {"sse3", c1 & 1},              {"sse4_1", (c1 >> 19) & 1},    {"sse4_2", (c1 >> 20) & 1},
      {"ssse3", (c1 >> 9) & 1},      {"avx", (c1 >> 28) & 1},       {"avx2", (b7 >> 5) & 1},
      {"bmi1", (b7 >> 3) & 1},       {"bmi2", (b7 >> 8) & 1},       {"f16c", (c1 >> 29) & 1},
      {"fma", (c1 >> 12) & 1},       {"lzcnt", (ce >> 5) & 1},      {"movbe", (c1 >> 22) & 1},
      {"osxsave", (c1 >> 27) & 1},   {"os_avx_state", (xcr0 & 0x6) == 0x6 ? 1u : 0u},
      {"avx512f", (b7 >> 16) & 1},   {"avx512bw", (b7 >> 30) & 1},  {"avx512cd", (b7 >> 28) & 1},
      {"avx512dq", (b7 >> 17) & 1},  {"avx512vl", (b7 >> 31) & 1},  {"os_avx512_state", (xcr0 & 0xe6) == 0xe6 ? 1u : 0u},
  };
  bool on = false;
  for (const Bit& bit : bits)
    if (std::strcmp(bit.name, name) == 0) on = bit.on != 0;
  (void)c7;
#else
  const bool on = false;
#endif
  // The test hook: a comma-separated list of features to treat as absent.
  if (const char* mask = std::getenv("SELFMODEL_CPU_CHECK_MASK")) {
    const std::size_t n = std::strlen(name);
    for (const char* p = mask; *p;) {
      const char* e = std::strchr(p, ',');
      const std::size_t len = e ? static_cast<std::size_t>(e - p) : std::strlen(p);
      if (len == n && std::strncmp(p, name, n) == 0) return false;
      p += len + (e ? 1 : 0);
    }
  }
  return on;
}

// 0..4 for "" / "x86-64" / "-v2" / "-v3" / "-v4"; -1 for a level this check does not know.
int level_number(const char* level) {
  if (std::strcmp(level, "") == 0 || std::strcmp(level, "x86-64") == 0) return 1;
  if (std::strcmp(level, "x86-64-v2") == 0) return 2;
  if (std::strcmp(level, "x86-64-v3") == 0) return 3;
  if (std::strcmp(level, "x86-64-v4") == 0) return 4;
  return -1;
}

// Runs before the library's static objects: exits with status 1 and a message naming the missing
// features when the CPU cannot run the level this library was compiled for. "native" builds are
// not checked (they are for the build machine only, by definition).
__attribute__((constructor(101))) void check_cpu_at_load() {
  const int level = level_number(SELFMODEL_COMPILED_ISA);
  if (level < 2) return;
  char missing[256] = "";
  for (int i = 0; i < kNumFeatures; ++i) {
    if (kFeatures[i].level > level || has_feature(kFeatures[i].name)) continue;
    if (missing[0]) std::strncat(missing, " ", sizeof missing - std::strlen(missing) - 1);
    std::strncat(missing, kFeatures[i].name, sizeof missing - std::strlen(missing) - 1);
  }
  if (!missing[0]) return;
  char msg[768];
  const int n = std::snprintf(msg, sizeof msg,
                              "selfmodel: this CPU cannot run this build of libselfmodel: it was compiled for "
                              "-march=%s, and the CPU (or OS) lacks: %s. Rebuild selfmodel for this machine, e.g. "
                              "cmake -DSELFMODEL_ARCH=x86-64-v2 (or -DSELFMODEL_NATIVE=ON on the machine that runs it).\n",
                              SELFMODEL_COMPILED_ISA, missing);
  if (n > 0) {
    const ssize_t w = ::write(2, msg, static_cast<std::size_t>(n) < sizeof msg ? static_cast<std::size_t>(n) : sizeof msg - 1);
    (void)w;
  }
  ::_exit(1);
}

}  // namespace

std::string compiled_instruction_set() { return SELFMODEL_COMPILED_ISA; }

std::vector<std::string> missing_cpu_features(const std::string& level) {
  const int lv = level_number(level.c_str());
  if (lv < 0)
    throw ConfigError("missing_cpu_features: expected an instruction-set level x86-64, x86-64-v2, x86-64-v3 or "
                      "x86-64-v4, found '" + level + "'");
  std::vector<std::string> out;
  for (const Feature& f : kFeatures)
    if (f.level <= lv && !has_feature(f.name)) out.emplace_back(f.name);
  return out;
}

}  // namespace selfmodel
