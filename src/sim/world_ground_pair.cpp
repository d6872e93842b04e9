// A link's compound against the ground's compound: Bullet's compound-compound collision with the
// tests that cannot fail taken out (see GroundCompoundAlgorithm in world_impl.hpp).
#include <cmath>

#include "sim/world_impl.hpp"

namespace selfmodel {
namespace world_detail {

namespace {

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

const btCollisionShape* GroundPassAlgorithm::ground_plane(const btCollisionObjectWrapper* body0,
                                                         const btCollisionObjectWrapper* body1) {
  const btCollisionShape* g = GroundCompoundAlgorithm::is_ground(body0->getCollisionShape()) ? body0->getCollisionShape()
                                                                                             : body1->getCollisionShape();
  return static_cast<const btCompoundShape*>(g)->getChildShape(0);
}

GroundCompoundAlgorithm::GroundCompoundAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1)
    : GroundPassAlgorithm(ci, body0, body1, ground_plane(body0, body1)) {
  ground_is_0_ = is_ground(body0->getCollisionShape());
  const auto* c0 = static_cast<const btCompoundShape*>(body0->getCollisionShape());
  const auto* c1 = static_cast<const btCompoundShape*>(body1->getCollisionShape());
  revision0_ = c0->getUpdateRevision();
  revision1_ = c1->getUpdateRevision();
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
    // A link child has at most one pair (the ground has one child); hulls_ names its algorithm.
    if (HullPlaneAlgorithm* hull = hulls_[static_cast<std::size_t>(ground_is_0_ ? pairs[i].m_indexB : pairs[i].m_indexA)].algo)
      hull->refresh_as_child(scratch_, result);
    else
      refresh_child_contacts(*static_cast<btCollisionAlgorithm*>(pairs[i].m_userPointer), scratch_, result);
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
        if (height - h.radius > h.algo->contact_reach() + kReachSafety) continue;  // Bullet would add nothing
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
  // A hull child's pair algorithm is kept in hulls_; any other is looked up in the pair cache.
  btCollisionAlgorithm* algo = hulls_[static_cast<std::size_t>(ground_is_0_ ? i1 : i0)].algo;
  btSimplePair* pair = algo ? nullptr : cache_.findPair(i0, i1);
  if (pair) {
    algo = static_cast<btCollisionAlgorithm*>(pair->m_userPointer);
  } else if (!algo) {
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

// --------------------------------------------------------------------------------------------
GroundConvexAlgorithm::GroundConvexAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                             const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                             bool swapped)
    : GroundPassAlgorithm(ci, body0, body1, ground_plane(body0, body1)), swapped_(swapped) {
  revision_ = static_cast<const btCompoundShape*>((swapped ? body1 : body0)->getCollisionShape())->getUpdateRevision();
}

GroundConvexAlgorithm::~GroundConvexAlgorithm() { remove_child_algorithm(); }

void GroundConvexAlgorithm::remove_child_algorithm() {
  if (!child_) return;
  child_->~btCollisionAlgorithm();
  m_dispatcher->freeCollisionAlgorithm(child_);
  child_ = nullptr;
  hull_ = nullptr;
}

void GroundConvexAlgorithm::getAllContactManifolds(btManifoldArray& manifolds) {
  if (child_) child_->getAllContactManifolds(manifolds);
}

void GroundConvexAlgorithm::processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                             const btDispatcherInfo& info, btManifoldResult* result) {
  const btCollisionObjectWrapper* ground_wrap = swapped_ ? body1 : body0;
  const btCollisionObjectWrapper* other_wrap = swapped_ ? body0 : body1;
  const auto* ground = static_cast<const btCompoundShape*>(ground_wrap->getCollisionShape());
  if (ground->getUpdateRevision() != revision_) {
    remove_child_algorithm();
    revision_ = ground->getUpdateRevision();
  }
  if (hull_)  // contacts kept from the last substep
    hull_->refresh_as_child(scratch_, result);
  else if (child_)
    refresh_child_contacts(*child_, scratch_, result);
  const btScalar distance = result->m_closestPointDistanceThreshold;
  const btVector3 d(distance, distance, distance);
  const bool fast = plane_box_unbounded_ && distance == 0 && finite_and_near(ground_wrap->getWorldTransform()) &&
                    finite_and_near(other_wrap->getWorldTransform());
  if (fast) {
    // The other shape's box always meets the plane's unbounded leaf, and the child box test
    // always passes; a far hull that keeps no contact is skipped (Bullet would add nothing).
    if (hull_ && !hull_->keeps_contacts()) {
      const btTransform plane_frame = ground_wrap->getWorldTransform() * ground->getChildTransform(0);
      const auto* plane = static_cast<const btStaticPlaneShape*>(ground->getChildShape(0));
      const btVector3 n = plane_frame.getBasis() * plane->getPlaneNormal();
      const btScalar height = n.dot(other_wrap->getWorldTransform() * hull_center_) - n.dot(plane_frame.getOrigin()) -
                              plane->getPlaneConstant();
      if (height - hull_radius_ > hull_->contact_reach() + kReachSafety) return;
    }
    process_child(ground_wrap, other_wrap, info, result, false);
    return;
  }
  // General path: the tree's one leaf against the other's box in the ground's frame, the child
  // box test, then removal of a child pair whose boxes no longer meet (Bullet's rules).
  const btTransform other_in_ground = ground_wrap->getWorldTransform().inverse() * other_wrap->getWorldTransform();
  btVector3 lo, hi;
  other_wrap->getCollisionShape()->getAabb(other_in_ground, lo, hi);
  const btDbvtNode* root = ground->getDynamicAabbTree()->m_root;
  if (root && Intersect(root->volume, btDbvtAabbMm::FromMM(lo - d, hi + d))) process_child(ground_wrap, other_wrap, info, result, true);
  if (child_) {
    btVector3 lo0, hi0, lo1, hi1;
    ground->getChildShape(0)->getAabb(ground_wrap->getWorldTransform() * ground->getChildTransform(0), lo0, hi0);
    other_wrap->getCollisionShape()->getAabb(other_wrap->getWorldTransform(), lo1, hi1);
    if (!TestAabbAgainstAabb2(lo0, hi0, lo1, hi1)) remove_child_algorithm();
  }
}

void GroundConvexAlgorithm::process_child(const btCollisionObjectWrapper* ground_wrap,
                                          const btCollisionObjectWrapper* other_wrap, const btDispatcherInfo& info,
                                          btManifoldResult* result, bool test_boxes) {
  const auto* ground = static_cast<const btCompoundShape*>(ground_wrap->getCollisionShape());
  const btCollisionShape* plane = ground->getChildShape(0);
  const btTransform t = ground_wrap->getWorldTransform() * ground->getChildTransform(0);
  if (test_boxes) {
    const btScalar dd = result->m_closestPointDistanceThreshold;
    btVector3 lo0, hi0, lo1, hi1;
    plane->getAabb(t, lo0, hi0);
    other_wrap->getCollisionShape()->getAabb(other_wrap->getWorldTransform(), lo1, hi1);
    if (!TestAabbAgainstAabb2(lo0 - btVector3(dd, dd, dd), hi0 + btVector3(dd, dd, dd), lo1, hi1)) return;
  }
  btCollisionObjectWrapper child_wrap(ground_wrap, plane, ground_wrap->getCollisionObject(), t, -1, 0);
  if (!child_) {
    child_ = m_dispatcher->findAlgorithm(&child_wrap, other_wrap, shared_manifold_, BT_CONTACT_POINT_ALGORITHMS);
    hull_ = dynamic_cast<HullPlaneAlgorithm*>(child_);
    if (hull_) {  // the hull's bounding sphere in its own frame
      btVector3 lo, hi;
      other_wrap->getCollisionShape()->getAabb(btTransform::getIdentity(), lo, hi);
      hull_center_ = 0.5 * (lo + hi);
      hull_radius_ = (0.5 * (hi - lo)).length();
    }
  }
  process_on_compound_side(*child_, ground_wrap, &child_wrap, 0, other_wrap, info, result);
}

btCollisionAlgorithm* GroundConvexCreateFunc::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                                       const btCollisionObjectWrapper* body0,
                                                                       const btCollisionObjectWrapper* body1) {
  if (GroundCompoundAlgorithm::is_ground((m_swapped ? body1 : body0)->getCollisionShape())) {
    void* mem = btAlignedAlloc(sizeof(GroundConvexAlgorithm), 16);
    return new (mem) GroundConvexAlgorithm(ci, body0, body1, m_swapped);
  }
  return fallback->CreateCollisionAlgorithm(ci, body0, body1);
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
                                       GroundCompoundCreateFunc& create, GroundConvexCreateFunc& ground_hull,
                                       GroundConvexCreateFunc& hull_ground) {
  create.fallback = config.getCollisionAlgorithmCreateFunc(COMPOUND_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE);
  ground_hull.fallback = config.getCollisionAlgorithmCreateFunc(COMPOUND_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE);
  hull_ground.fallback = config.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE);
  if (!create.fallback || !ground_hull.fallback || !hull_ground.fallback) return false;
  ground_hull.m_swapped = false;
  hull_ground.m_swapped = true;
  dispatcher.registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE, &create);
  dispatcher.registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE, &ground_hull);
  dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE, &hull_ground);
  return true;
}

}  // namespace world_detail
}  // namespace selfmodel
