#pragma once
// Private: the world's broadphase, Bullet's btDbvtBroadphase with an exact shortcut in the
// search for new pairs after a box moves (see RobotBroadphase).
#include <vector>

#include "sim/bullet.hpp"

namespace selfmodel::world_detail {

// Bullet's hashed pair cache, counting pair removals (every removal, also the cleanup's and a
// destroyed proxy's, goes through removeOverlappingPair), so that RobotBroadphase can trust a
// pair it found in the cache for as long as nothing was removed.
class RobotPairCache : public btHashedOverlappingPairCache {
 public:
  void* removeOverlappingPair(btBroadphaseProxy* proxy0, btBroadphaseProxy* proxy1, btDispatcher* dispatcher) override {
    ++removals_;
    return btHashedOverlappingPairCache::removeOverlappingPair(proxy0, proxy1, dispatcher);
  }
  /// Pairs removed so far.
  unsigned long removals() const { return removals_; }

 private:
  unsigned long removals_ = 0;
};

// btDbvtBroadphase, except how a moved proxy's overlaps are found. Bullet walks both trees with
// the proxy's new box after every update and hands each overlapping proxy to the pair cache
// (addOverlappingPair), counting them in m_newpairs. For a pair that exists already, or that the
// filter rejects, that call changes nothing; only the count and the pairs it creates matter.
// With a few dozen proxies, all of them overlapping the ground's unbounded box, a direct scan of
// every proxy's leaf box is cheaper than the walk: when the scan finds no new, accepted pair it
// adds its count and stops; otherwise Bullet's walk runs as before, so new pairs enter the cache
// in Bullet's order. The scan sees the leaves the walk reports, because every tree node's box
// contains its leaves' boxes; a non-finite box (which breaks that) turns the scan off for good.
// The trees, their updates, the stages and the cleanup are Bullet's own code. The scan remembers
// per ordered proxy pair what the filter said (the world never changes a proxy's group, mask or
// self-collision table after building it) and that the pair was in the cache (until the next
// removal), so a scan costs a box test and a table lookup per proxy.
class RobotBroadphase : public btDbvtBroadphase {
 public:
  explicit RobotBroadphase(RobotPairCache* cache) : btDbvtBroadphase(cache), cache_(cache) {}

  btBroadphaseProxy* createProxy(const btVector3& aabb_min, const btVector3& aabb_max, int shape_type, void* user,
                                 int group, int mask, btDispatcher* dispatcher) override;
  void destroyProxy(btBroadphaseProxy* proxy, btDispatcher* dispatcher) override;
  /// Bullet's update of `proxy`'s box, then (when Bullet would look for overlaps) the search above.
  void setAabb(btBroadphaseProxy* proxy, const btVector3& aabb_min, const btVector3& aabb_max,
               btDispatcher* dispatcher) override;

  /// How many overlap searches the scan settled and how many ran Bullet's tree walk.
  long scans() const { return scans_; }
  long walks() const { return walks_; }
  /// False once a non-finite box was seen: every search is Bullet's walk from then on.
  bool scanning() const { return scanning_; }

 private:
  void find_pairs(btDbvtProxy* proxy);
  void walk_trees(btDbvtProxy* proxy);

  std::size_t key(const btDbvtProxy* a, const btDbvtProxy* b) const {
    return static_cast<std::size_t>(a->m_uniqueId) * stride_ + static_cast<std::size_t>(b->m_uniqueId);
  }
  void reset_memory();

  RobotPairCache* cache_;
  std::vector<btDbvtProxy*> proxies_;
  std::size_t stride_ = 0;            // largest unique id + 1
  std::vector<char> accepted_;        // per key: 0 not asked yet, 1 rejected, 2 accepted by the filter
  std::vector<unsigned long> known_;  // per key: removals() + 1 when last found in the cache, else 0
  bool scanning_ = true;
  long scans_ = 0, walks_ = 0;
};

}  // namespace selfmodel::world_detail
