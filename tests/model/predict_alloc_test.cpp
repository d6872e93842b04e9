// SelfModel::predict does not touch the heap once its workspace is prepared (every mode).
// malloc/calloc/realloc are interposed for the whole process, as in tests/nn/alloc_test.cpp.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "model/linear_system.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/model/self_model.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocs{0};
}  // namespace

extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocs.fetch_add(1);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t s) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocs.fetch_add(1);
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocs.fetch_add(1);
  return __libc_realloc(p, n);
}

using namespace selfmodel;

TEST(PredictAlloc, NoHeapAllocationOncePrepared) {
  const auto sys = test::make_linear_system(5, 2, 1);
  SelfModelOptions o;
  o.hidden = {32, 32};
  o.ensemble = 4;
  o.max_epochs = 2;
  const SelfModel m = fit_self_model(test::make_linear_dataset(sys, 10, 20, 2), o, 0);
  const int b = 64;
  Eigen::MatrixXd s = Eigen::MatrixXd::Random(5, b), a = Eigen::MatrixXd::Random(2, b);
  Eigen::MatrixXd next(5, b), spread(5, b);
  PredictWorkspace ws;
  m.prepare(ws, b);
  Rng rng(1);
  g_allocs = 0;
  g_counting = true;
  for (int rep = 0; rep < 3; ++rep) {
    m.predict(s, a, next, ws, PredictMode::kMean);
    m.predict(s, a, next, ws, PredictMode::kMember, 2);
    m.predict(s, a, next, ws, PredictMode::kRandomMember, 0, &rng);
    m.predict(s.leftCols(10), a.leftCols(10), next.leftCols(10), ws, PredictMode::kRandomMember, 0, &rng);
    m.predict_with_spread(s, a, next, spread, ws);
  }
  g_counting = false;
  EXPECT_EQ(g_allocs.load(), 0);
}
