// RobotBroadphase (src/sim/world_broadphase.cpp) must leave the pair cache exactly as Bullet's
// btDbvtBroadphase does: the same pairs in the same array order after every update and cleanup,
// and the same new-pair count (which sets how much of the cache the next cleanup scans), for
// boxes that move, jump, cross an unbounded box (the ground's) and are filtered by a table.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "sim/world_broadphase.hpp"

using namespace selfmodel::world_detail;

namespace {

// Accepts a pair by a fixed random table on the two unique ids (both orders alike), as the
// world's filter is fixed per pair of colliders.
struct TableFilter : btOverlapFilterCallback {
  std::vector<char> accept;  // 64 x 64
  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override {
    const int i = std::min(a->m_uniqueId, b->m_uniqueId), j = std::max(a->m_uniqueId, b->m_uniqueId);
    return accept[static_cast<std::size_t>(i * 64 + j)] != 0;
  }
};

std::vector<std::pair<int, int>> pairs_of(btOverlappingPairCache& cache) {
  std::vector<std::pair<int, int>> out;
  btBroadphasePairArray& a = cache.getOverlappingPairArray();
  for (int i = 0; i < a.size(); ++i) out.emplace_back(a[i].m_pProxy0->m_uniqueId, a[i].m_pProxy1->m_uniqueId);
  return out;
}

struct Box {
  btVector3 lo, hi;
};

// Runs Bullet's broadphase and ours side by side on the same boxes; `poison` makes one box
// non-finite at that step (-1: never). Returns ours for its counters.
void compare(std::uint64_t seed, int poison, long* scans, long* walks, bool* scanning_at_end) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  TableFilter filter;
  filter.accept.resize(64 * 64);
  for (auto& a : filter.accept) a = u(rng) > -0.4;  // 70 % of the pairs accepted
  btHashedOverlappingPairCache bullet_cache;
  RobotPairCache our_cache;
  bullet_cache.setOverlapFilterCallback(&filter);
  our_cache.setOverlapFilterCallback(&filter);
  btDbvtBroadphase bullet(&bullet_cache);
  RobotBroadphase ours(&our_cache);
  const double big = 1e30;
  std::vector<Box> boxes{{btVector3(-big, -big, -big), btVector3(big, big, 0)}};  // the ground
  const int n = 24;
  for (int i = 0; i < n; ++i) {
    const btVector3 c(0.5 * u(rng), 0.5 * u(rng), 0.2 + 0.3 * u(rng)), h(0.05 + 0.05 * u(rng), 0.1, 0.1);
    boxes.push_back({c - h, c + h});
  }
  std::vector<btBroadphaseProxy*> pb, po;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const int group = i == 0 ? btBroadphaseProxy::StaticFilter : btBroadphaseProxy::DefaultFilter;
    pb.push_back(bullet.createProxy(boxes[i].lo, boxes[i].hi, 0, nullptr, group, -1, nullptr));
    po.push_back(ours.createProxy(boxes[i].lo, boxes[i].hi, 0, nullptr, group, -1, nullptr));
  }
  for (int step = 0; step < 300; ++step) {
    for (int i = 1; i <= n; ++i) {
      if (u(rng) < -0.8) continue;  // some boxes rest, and end up in the fixed set
      const double jump = u(rng) > 0.97 ? 0.6 : 0.02;  // mostly moving, sometimes teleporting
      const btVector3 d(jump * u(rng), jump * u(rng), jump * u(rng));
      Box& b = boxes[static_cast<std::size_t>(i)];
      b.lo += d;
      b.hi += d;
      if (b.lo.z() < -0.3 || b.hi.z() > 0.8) b.lo.setZ(0.1), b.hi.setZ(0.3);
      btVector3 lo = b.lo;
      if (step == poison && i == 5) lo.setX(std::numeric_limits<double>::quiet_NaN());
      bullet.setAabb(pb[static_cast<std::size_t>(i)], lo, b.hi, nullptr);
      ours.setAabb(po[static_cast<std::size_t>(i)], lo, b.hi, nullptr);
      ASSERT_EQ(bullet.m_newpairs, ours.m_newpairs) << "seed " << seed << " step " << step << " box " << i;
      ASSERT_EQ(pairs_of(bullet_cache), pairs_of(our_cache)) << "seed " << seed << " step " << step << " box " << i;
    }
    bullet.calculateOverlappingPairs(nullptr);
    ours.calculateOverlappingPairs(nullptr);
    ASSERT_EQ(pairs_of(bullet_cache), pairs_of(our_cache)) << "seed " << seed << " after cleanup of step " << step;
    ASSERT_EQ(bullet.m_cid, ours.m_cid) << "seed " << seed << " step " << step;
  }
  *scans += ours.scans();
  *walks += ours.walks();
  *scanning_at_end = ours.scanning();
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    bullet.destroyProxy(pb[i], nullptr);
    ours.destroyProxy(po[i], nullptr);
  }
}

}  // namespace

TEST(RobotBroadphase, SamePairsInTheSameOrderAsBullet) {
  long scans = 0, walks = 0;
  bool scanning = false;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    compare(seed, -1, &scans, &walks, &scanning);
    EXPECT_TRUE(scanning);
  }
  // Both ways must have been taken many times, or the comparison proves little.
  EXPECT_GT(scans, 5000) << walks;
  EXPECT_GT(walks, 500) << scans;
}

TEST(RobotBroadphase, ANonFiniteBoxTurnsTheScanOff) {
  long scans = 0, walks = 0;
  bool scanning = true;
  compare(7, 100, &scans, &walks, &scanning);
  EXPECT_FALSE(scanning);
  EXPECT_GT(walks, 1000);  // every search after step 100 walks the trees
}
