// A link's compound against the ground's compound: Bullet's compound-compound collision with the
// tests that cannot fail taken out (see GroundCompoundAlgorithm in world_impl.hpp).
#include <cmath>

#include "sim/world_impl.hpp"

namespace selfmodel {
namespace world_detail {

namespace {

// Beyond this the fast path's "every box test passes" argument is not made (the plane's box
// is +-1e30; see the constructor); such a state is already far outside any simulation.
constexpr btScalar kFarOrigin = 1e15;
constexpr btScalar kSafety = 1e-7;  // as in world_hull_plane.cpp

bool finite_and_near(const btTransform& t) {
  const btMatrix3x3& b = t.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(b[r][c])) return false;
  for (int i = 0; i < 3; ++i)
    if (!(std::fabs(t.getOrigin()[i]) < kFarOrigin)) return false;
  return true;
}

// Bullet's node test of the two trees: b's box moved into a's frame by `xform`, grown by the
// distance threshold.
bool nodes_overlap(const btDbvtAabbMm& a, const btDbvtAabbMm& b, const btTransform& xform, btScalar distance) {
  btVector3 lo, hi;
  btTransformAabb(b.Mins(), b.Maxs(), 0, xform, lo, hi);
  const btVector3 d(distance, distance, distance);
  return Intersect(a, btDbvtAabbMm::FromMM(lo - d, hi + d));
}

}  // namespace

bool GroundCompoundAlgorithm::is_ground(const btCollisionShape* shape) {
  if (!shape->isCompound()) return false;
  const auto* c = static_cast<const btCompoundShape*>(shape);
  return c->getNumChildShapes() == 1 && c->getChildShape(0)->getShapeType() == STATIC_PLANE_PROXYTYPE &&
         c->getDynamicAabbTree() != nullptr;
}

GroundCompoundAlgorithm::GroundCompoundAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1)
    : btActivatingCollisionAlgorithm(ci, body0, body1), shared_manifold_(ci.m_manifold) {
  ground_is_0_ = is_ground(body0->getCollisionShape());
  const auto* c0 = static_cast<const btCompoundShape*>(body0->getCollisionShape());
  const auto* c1 = static_cast<const btCompoundShape*>(body1->getCollisionShape());
  revision0_ = c0->getUpdateRevision();
  revision1_ = c1->getUpdateRevision();
  // The fast path rests on the plane's box being unbounded, as Bullet makes it.
  const btCompoundShape* ground = ground_is_0_ ? c0 : c1;
  btVector3 lo, hi;
  ground->getChildShape(0)->getAabb(btTransform::getIdentity(), lo, hi);
  plane_box_unbounded_ = lo.x() <= -1e25 && lo.y() <= -1e25 && lo.z() <= -1e25 && hi.x() >= 1e25 &&
                         hi.y() >= 1e25 && hi.z() >= 1e25;
  leaf_order_ = traversal(c0->getDynamicAabbTree()->m_root, c1->getDynamicAabbTree()->m_root, nullptr, 0);
  const btCompoundShape* link = ground_is_0_ ? c1 : c0;
  hulls_.assign(static_cast<std::size_t>(link->getNumChildShapes()), HullChild{});
}

GroundCompoundAlgorithm::~GroundCompoundAlgorithm() { remove_child_algorithms(); }

std::vector<std::pair<int, int>> GroundCompoundAlgorithm::traversal(const btDbvtNode* root0, const btDbvtNode* root1,
                                                                    const btTransform* xform, btScalar distance) {
  // Bullet's order: a stack of node pairs, the last pushed popped first; internal nodes push
  // their children 0 then 1. Without `xform` every node pair is taken to overlap.
  std::vector<std::pair<int, int>> leaves;
  if (!root0 || !root1) return leaves;
  std::vector<std::pair<const btDbvtNode*, const btDbvtNode*>> stack{{root0, root1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (xform && !nodes_overlap(a->volume, b->volume, *xform, distance)) continue;
    if (a->isinternal() && b->isinternal()) {
      stack.push_back({a->childs[0], b->childs[0]});
      stack.push_back({a->childs[1], b->childs[0]});
      stack.push_back({a->childs[0], b->childs[1]});
      stack.push_back({a->childs[1], b->childs[1]});
    } else if (a->isinternal()) {
      stack.push_back({a->childs[0], b});
      stack.push_back({a->childs[1], b});
    } else if (b->isinternal()) {
      stack.push_back({a, b->childs[0]});
      stack.push_back({a, b->childs[1]});
    } else {
      leaves.emplace_back(a->dataAsInt, b->dataAsInt);
    }
  }
  return leaves;
}

void GroundCompoundAlgorithm::remove_child_algorithms() {
  btSimplePairArray& pairs = cache_.getOverlappingPairArray();
  for (int i = 0; i < pairs.size(); ++i) {
    if (!pairs[i].m_userPointer) continue;
    auto* algo = static_cast<btCollisionAlgorithm*>(pairs[i].m_userPointer);
    algo->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(algo);
  }
  cache_.removeAllPairs();
  for (auto& h : hulls_) h = HullChild{};
}

void GroundCompoundAlgorithm::getAllContactManifolds(btManifoldArray& manifolds) {
  btSimplePairArray& pairs = cache_.getOverlappingPairArray();
  for (int i = 0; i < pairs.size(); ++i)
    if (pairs[i].m_userPointer) static_cast<btCollisionAlgorithm*>(pairs[i].m_userPointer)->getAllContactManifolds(manifolds);
}

void GroundCompoundAlgorithm::processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                               const btDispatcherInfo& info, btManifoldResult* result) {
  const auto* c0 = static_cast<const btCompoundShape*>(body0->getCollisionShape());
  const auto* c1 = static_cast<const btCompoundShape*>(body1->getCollisionShape());
  if (c0->getUpdateRevision() != revision0_ || c1->getUpdateRevision() != revision1_) {
    remove_child_algorithms();
    revision0_ = c0->getUpdateRevision();
    revision1_ = c1->getUpdateRevision();
    leaf_order_ = traversal(c0->getDynamicAabbTree()->m_root, c1->getDynamicAabbTree()->m_root, nullptr, 0);
    hulls_.assign(static_cast<std::size_t>((ground_is_0_ ? c1 : c0)->getNumChildShapes()), HullChild{});
  }

  // Contact points kept from the last substep are refreshed first, child pair by child pair.
  btSimplePairArray& pairs = cache_.getOverlappingPairArray();
  for (int i = 0; i < pairs.size(); ++i) {
    if (!pairs[i].m_userPointer) continue;
    static_cast<btCollisionAlgorithm*>(pairs[i].m_userPointer)->getAllContactManifolds(scratch_);
    for (int m = 0; m < scratch_.size(); ++m) {
      if (!scratch_[m]->getNumContacts()) continue;
      result->setPersistentManifold(scratch_[m]);
      result->refreshContactPoints();
      result->setPersistentManifold(nullptr);
    }
    scratch_.resize(0);
  }

  const btScalar distance = result->m_closestPointDistanceThreshold;
  // Fast path: with finite, near poses every node and child box test against the plane's
  // unbounded box passes, so the pairs are those of the fixed traversal order and none is
  // removed; far hulls are then skipped before their transform is formed.
  const bool fast = plane_box_unbounded_ && distance == 0 && finite_and_near(body0->getWorldTransform()) &&
                    finite_and_near(body1->getWorldTransform());
  const btCollisionObjectWrapper* ground_wrap = ground_is_0_ ? body0 : body1;
  const btCollisionObjectWrapper* link_wrap = ground_is_0_ ? body1 : body0;
  const auto* ground_shape = static_cast<const btCompoundShape*>(ground_wrap->getCollisionShape());
  const btTransform plane_frame = ground_wrap->getWorldTransform() * ground_shape->getChildTransform(0);
  const auto* plane = static_cast<const btStaticPlaneShape*>(ground_shape->getChildShape(0));
  const btVector3 n_world = plane_frame.getBasis() * plane->getPlaneNormal();
  const btScalar plane_offset = n_world.dot(plane_frame.getOrigin()) + plane->getPlaneConstant();

  std::vector<std::pair<int, int>> general_order;
  if (!fast) {
    const btTransform xform = body0->getWorldTransform().inverse() * body1->getWorldTransform();
    general_order = traversal(c0->getDynamicAabbTree()->m_root, c1->getDynamicAabbTree()->m_root, &xform, distance);
  }
  for (const auto& [i0, i1] : fast ? leaf_order_ : general_order) {
    const int link_child = ground_is_0_ ? i1 : i0;
    if (fast) {
      const HullChild& h = hulls_[static_cast<std::size_t>(link_child)];
      if (h.algo && !h.algo->keeps_contacts()) {
        const btScalar height = n_world.dot(link_wrap->getWorldTransform() * h.center) - plane_offset;
        if (height - h.radius > h.algo->contact_reach() + kSafety) continue;  // Bullet would add nothing
      }
    }
    process_leaf(body0, body1, i0, i1, info, result, !fast);
  }

  if (fast) return;
  // Child pairs whose boxes no longer overlap lose their algorithm (Bullet's rule).
  std::vector<std::pair<int, int>> removed;
  const btVector3 d(distance, distance, distance);
  for (int i = 0; i < pairs.size(); ++i) {
    if (!pairs[i].m_userPointer) continue;
    btVector3 lo0, hi0, lo1, hi1;
    c0->getChildShape(pairs[i].m_indexA)
        ->getAabb(body0->getWorldTransform() * c0->getChildTransform(pairs[i].m_indexA), lo0, hi0);
    c1->getChildShape(pairs[i].m_indexB)
        ->getAabb(body1->getWorldTransform() * c1->getChildTransform(pairs[i].m_indexB), lo1, hi1);
    if (TestAabbAgainstAabb2(lo0 - d, hi0 + d, lo1 - d, hi1 + d)) continue;
    auto* algo = static_cast<btCollisionAlgorithm*>(pairs[i].m_userPointer);
    algo->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(algo);
    hulls_[static_cast<std::size_t>(ground_is_0_ ? pairs[i].m_indexB : pairs[i].m_indexA)] = HullChild{};
    removed.emplace_back(pairs[i].m_indexA, pairs[i].m_indexB);
  }
  for (const auto& [a, b] : removed) cache_.removeOverlappingPair(a, b);
}

void GroundCompoundAlgorithm::process_leaf(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                           int i0, int i1, const btDispatcherInfo& info, btManifoldResult* result,
                                           bool test_boxes) {
  const auto* c0 = static_cast<const btCompoundShape*>(body0->getCollisionShape());
  const auto* c1 = static_cast<const btCompoundShape*>(body1->getCollisionShape());
  const btCollisionShape* s0 = c0->getChildShape(i0);
  const btCollisionShape* s1 = c1->getChildShape(i1);
  const btTransform t0 = body0->getWorldTransform() * c0->getChildTransform(i0);
  const btTransform t1 = body1->getWorldTransform() * c1->getChildTransform(i1);
  if (test_boxes) {
    btVector3 lo0, hi0, lo1, hi1;
    s0->getAabb(t0, lo0, hi0);
    s1->getAabb(t1, lo1, hi1);
    const btScalar d = result->m_closestPointDistanceThreshold;
    if (!TestAabbAgainstAabb2(lo0 - btVector3(d, d, d), hi0 + btVector3(d, d, d), lo1, hi1)) return;
  }
  btCollisionObjectWrapper w0(body0, s0, body0->getCollisionObject(), t0, -1, i0);
  btCollisionObjectWrapper w1(body1, s1, body1->getCollisionObject(), t1, -1, i1);
  btCollisionAlgorithm* algo = nullptr;
  if (btSimplePair* pair = cache_.findPair(i0, i1)) {
    algo = static_cast<btCollisionAlgorithm*>(pair->m_userPointer);
  } else {
    algo = m_dispatcher->findAlgorithm(&w0, &w1, shared_manifold_, BT_CONTACT_POINT_ALGORITHMS);
    cache_.addOverlappingPair(i0, i1)->m_userPointer = algo;
    if (auto* hull = dynamic_cast<HullPlaneAlgorithm*>(algo)) {
      // Its bounding sphere in the link compound's frame, for the fast path's first test.
      const btCompoundShape* link = ground_is_0_ ? c1 : c0;
      const int k = ground_is_0_ ? i1 : i0;
      btVector3 lo, hi;
      link->getChildShape(k)->getAabb(btTransform::getIdentity(), lo, hi);
      hulls_[static_cast<std::size_t>(k)] =
          HullChild{hull, link->getChildTransform(k) * (0.5 * (lo + hi)), (0.5 * (hi - lo)).length()};
    }
  }
  const btCollisionObjectWrapper* keep0 = result->getBody0Wrap();
  const btCollisionObjectWrapper* keep1 = result->getBody1Wrap();
  result->setBody0Wrap(&w0);
  result->setBody1Wrap(&w1);
  result->setShapeIdentifiersA(-1, i0);
  result->setShapeIdentifiersB(-1, i1);
  algo->processCollision(&w0, &w1, info, result);
  result->setBody0Wrap(keep0);
  result->setBody1Wrap(keep1);
}

btCollisionAlgorithm* GroundCompoundCreateFunc::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                                         const btCollisionObjectWrapper* body0,
                                                                         const btCollisionObjectWrapper* body1) {
  const bool ground0 = GroundCompoundAlgorithm::is_ground(body0->getCollisionShape());
  const bool ground1 = GroundCompoundAlgorithm::is_ground(body1->getCollisionShape());
  const auto* other = static_cast<const btCompoundShape*>((ground0 ? body1 : body0)->getCollisionShape());
  if (ground0 != ground1 && other->getDynamicAabbTree()) {
    // Not from the dispatcher's pool, whose elements are sized for Bullet's own algorithms;
    // freeCollisionAlgorithm frees memory from outside the pool with btAlignedFree.
    void* mem = btAlignedAlloc(sizeof(GroundCompoundAlgorithm), 16);
    return new (mem) GroundCompoundAlgorithm(ci, body0, body1);
  }
  return fallback->CreateCollisionAlgorithm(ci, body0, body1);
}

bool install_ground_compound_algorithm(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                                       GroundCompoundCreateFunc& create) {
  create.fallback = config.getCollisionAlgorithmCreateFunc(COMPOUND_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE);
  if (!create.fallback) return false;
  dispatcher.registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE, &create);
  return true;
}

}  // namespace world_detail
}  // namespace selfmodel
