// The world's broadphase: Bullet's, with the overlap search after a box update done by a scan
// when that gives the same result (see RobotBroadphase in world_broadphase.hpp).
#include "sim/world_broadphase.hpp"

#include <algorithm>
#include <cmath>

namespace selfmodel::world_detail {

namespace {

bool finite_box(const btVector3& lo, const btVector3& hi) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i])) return false;
  return true;
}

// What Bullet's tree collider does for each leaf pair the walk reports.
struct PairCollector : btDbvt::ICollide {
  btDbvtBroadphase* broadphase;
  explicit PairCollector(btDbvtBroadphase* b) : broadphase(b) {}
  using btDbvt::ICollide::Process;
  void Process(const btDbvtNode* a, const btDbvtNode* b) override {
    if (a == b) return;
    broadphase->m_paircache->addOverlappingPair(static_cast<btDbvtProxy*>(a->data), static_cast<btDbvtProxy*>(b->data));
    ++broadphase->m_newpairs;
  }
};

}  // namespace

btBroadphaseProxy* RobotBroadphase::createProxy(const btVector3& aabb_min, const btVector3& aabb_max, int shape_type,
                                                void* user, int group, int mask, btDispatcher* dispatcher) {
  if (!finite_box(aabb_min, aabb_max)) scanning_ = false;
  btBroadphaseProxy* p = btDbvtBroadphase::createProxy(aabb_min, aabb_max, shape_type, user, group, mask, dispatcher);
  proxies_.push_back(static_cast<btDbvtProxy*>(p));
  reset_memory();
  return p;
}

void RobotBroadphase::reset_memory() {
  int largest = 0;
  for (const btDbvtProxy* q : proxies_) largest = std::max(largest, q->m_uniqueId);
  stride_ = static_cast<std::size_t>(largest) + 1;
  accepted_.assign(stride_ * stride_, 0);
  known_.assign(stride_ * stride_, 0);
}

void RobotBroadphase::destroyProxy(btBroadphaseProxy* proxy, btDispatcher* dispatcher) {
  proxies_.erase(std::remove(proxies_.begin(), proxies_.end(), static_cast<btDbvtProxy*>(proxy)), proxies_.end());
  btDbvtBroadphase::destroyProxy(proxy, dispatcher);
  reset_memory();
}

void RobotBroadphase::setAabb(btBroadphaseProxy* proxy, const btVector3& aabb_min, const btVector3& aabb_max,
                              btDispatcher* dispatcher) {
  if (!finite_box(aabb_min, aabb_max)) scanning_ = false;
  // Bullet's update with its own search deferred; it sets m_needcleanup exactly when it would
  // have searched, which tells us to search here instead.
  const bool cleanup_before = m_needcleanup;
  m_needcleanup = false;
  m_deferedcollide = true;
  btDbvtBroadphase::setAabb(proxy, aabb_min, aabb_max, dispatcher);
  m_deferedcollide = false;
  const bool search = m_needcleanup;
  m_needcleanup = cleanup_before || search;
  if (search) find_pairs(static_cast<btDbvtProxy*>(proxy));
}

void RobotBroadphase::walk_trees(btDbvtProxy* proxy) {
  ++walks_;
  PairCollector collector(this);
  m_sets[1].collideTTpersistentStack(m_sets[1].m_root, proxy->leaf, collector);
  m_sets[0].collideTTpersistentStack(m_sets[0].m_root, proxy->leaf, collector);
}

void RobotBroadphase::find_pairs(btDbvtProxy* proxy) {
  if (!scanning_) {
    walk_trees(proxy);
    return;
  }
  const btDbvtVolume& box = proxy->leaf->volume;
  int overlaps = 0;
  for (btDbvtProxy* q : proxies_) {
    if (q == proxy || !Intersect(q->leaf->volume, box)) continue;
    ++overlaps;
    // The walk's addOverlappingPair(q, proxy) changes nothing for a rejected or existing pair;
    // a pair it would create means the walk must run.
    const std::size_t k = key(q, proxy);
    if (!accepted_[k]) accepted_[k] = cache_->needsBroadphaseCollision(q, proxy) ? 2 : 1;
    if (accepted_[k] == 1 || known_[k] == cache_->removals() + 1) continue;
    if (cache_->findPair(q, proxy)) {
      known_[k] = cache_->removals() + 1;
      continue;
    }
    walk_trees(proxy);
    return;
  }
  ++scans_;
  m_newpairs += overlaps;
}

}  // namespace selfmodel::world_detail
