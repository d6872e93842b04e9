// SelfModel::predict and predict_members do not touch the heap once their workspace is prepared
// (every mode, deterministic and gaussian members).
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

namespace {

void expect_no_allocation(MemberType type) {
  const auto sys = test::make_linear_system(5, 2, 1);
  SelfModelOptions o;
  o.hidden = {32, 32};
  o.ensemble = 4;
  o.max_epochs = 2;
  o.member = type;
  const SelfModel m = fit_self_model(test::make_linear_dataset(sys, 10, 20, 2), o, 0);
  const int b = 64;
  Eigen::MatrixXd s = Eigen::MatrixXd::Random(5, b), a = Eigen::MatrixXd::Random(2, b);
  Eigen::MatrixXd next(5, b), spread(5, b);
  PredictWorkspace ws;
  m.prepare(ws, b);
  Rng rng(1);
  MemberPredictions mp;
  m.predict_members(s, a, mp, ws);  // sizes mp
  g_allocs = 0;
  g_counting = true;
  for (int rep = 0; rep < 3; ++rep) {
    m.predict(s, a, next, ws, PredictMode::kMean);
    m.predict(s, a, next, ws, PredictMode::kMember, 2);
    m.predict(s, a, next, ws, PredictMode::kRandomMember, 0, &rng);
    m.predict(s.leftCols(10), a.leftCols(10), next.leftCols(10), ws, PredictMode::kRandomMember, 0, &rng);
    m.predict_with_spread(s, a, next, spread, ws);
    m.predict_members(s, a, mp, ws);
    m.predict_members(s.leftCols(10), a.leftCols(10), mp, ws);
  }
  g_counting = false;
  EXPECT_EQ(g_allocs.load(), 0);
}

}  // namespace

TEST(PredictAlloc, NoHeapAllocationOncePrepared) { expect_no_allocation(MemberType::kDeterministic); }

// Gaussian members: the mean head on every path, and σ in predict_members.
TEST(PredictAlloc, NoHeapAllocationOncePreparedGaussian) { expect_no_allocation(MemberType::kGaussian); }
