#pragma once
// Test support: counts heap allocations of the whole process. Include in exactly ONE
// translation unit of a test executable: it defines malloc/calloc/realloc, which win over
// libc's for libselfmodel.so too, so operator new and Eigen's aligned_malloc (std::malloc) are
// both counted.
#include <atomic>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace selfmodel::test_support {
/// While true, every malloc/calloc/realloc increments g_allocs.
inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_allocs{0};

}  // namespace selfmodel::test_support

extern "C" void* malloc(std::size_t n) {
  if (selfmodel::test_support::g_counting.load(std::memory_order_relaxed))
    selfmodel::test_support::g_allocs.fetch_add(1);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t s) {
  if (selfmodel::test_support::g_counting.load(std::memory_order_relaxed))
    selfmodel::test_support::g_allocs.fetch_add(1);
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (selfmodel::test_support::g_counting.load(std::memory_order_relaxed))
    selfmodel::test_support::g_allocs.fetch_add(1);
  return __libc_realloc(p, n);
}
