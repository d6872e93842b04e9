// SelfModel::predict does not touch the heap once its workspace is prepared (every mode).
// malloc/calloc/realloc are interposed for the whole process, as in tests/nn/alloc_test.cpp.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "model/linear_system.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/model/self_model.hpp"

#include "support/malloc_counter.hpp"

using selfmodel::test_support::g_allocs;
using selfmodel::test_support::g_counting;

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
