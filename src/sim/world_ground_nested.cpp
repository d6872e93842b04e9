// A compound (a mesh's hulls, nested in a link's compound) against the ground plane: Bullet's
// compound-versus-shape collision with the tests that cannot fail taken out (see
// CompoundPlaneAlgorithm in world_impl.hpp).
#include "sim/world_impl.hpp"

namespace selfmodel {
namespace world_detail {

CompoundPlaneAlgorithm::CompoundPlaneAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                               const btCollisionObjectWrapper* body0,
                                               const btCollisionObjectWrapper* body1, bool swapped)
    : GroundPassAlgorithm(ci, body0, body1, (swapped ? body0 : body1)->getCollisionShape()), swapped_(swapped) {
  reset_children(static_cast<const btCompoundShape*>((swapped ? body1 : body0)->getCollisionShape()));
}

CompoundPlaneAlgorithm::~CompoundPlaneAlgorithm() { remove_child_algorithms(); }

void CompoundPlaneAlgorithm::reset_children(const btCompoundShape* compound) {
  revision_ = compound->getUpdateRevision();
  children_.assign(static_cast<std::size_t>(compound->getNumChildShapes()), Child{});
  // Bullet's leaf order with every node overlapping: a stack, last pushed popped first,
  // internal nodes pushing children 0 then 1.
  leaf_order_.clear();
  std::vector<const btDbvtNode*> stack;
  if (compound->getDynamicAabbTree() && compound->getDynamicAabbTree()->m_root)
    stack.push_back(compound->getDynamicAabbTree()->m_root);
  while (!stack.empty()) {
    const btDbvtNode* n = stack.back();
    stack.pop_back();
    if (n->isinternal()) {
      stack.push_back(n->childs[0]);
      stack.push_back(n->childs[1]);
    } else {
      leaf_order_.push_back(n->dataAsInt);
    }
  }
}

void CompoundPlaneAlgorithm::remove_child_algorithms() {
  for (Child& c : children_) {
    if (!c.algo) continue;
    c.algo->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(c.algo);
    c = Child{};
  }
}

void CompoundPlaneAlgorithm::getAllContactManifolds(btManifoldArray& manifolds) {
  for (Child& c : children_)
    if (c.algo) c.algo->getAllContactManifolds(manifolds);
}

void CompoundPlaneAlgorithm::processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                              const btDispatcherInfo& info, btManifoldResult* result) {
  const btCollisionObjectWrapper* compound_wrap = swapped_ ? body1 : body0;
  const btCollisionObjectWrapper* plane_wrap = swapped_ ? body0 : body1;
  const auto* compound = static_cast<const btCompoundShape*>(compound_wrap->getCollisionShape());
  if (compound->getUpdateRevision() != revision_) {
    remove_child_algorithms();
    reset_children(compound);
  }
  if (children_.empty()) return;
  // Contacts kept from the last substep are refreshed first, child by child in index order.
  for (Child& c : children_) {
    if (c.hull)
      c.hull->refresh_as_child(scratch_, result);
    else if (c.algo)
      refresh_child_contacts(*c.algo, scratch_, result);
  }
  const btScalar distance = result->m_closestPointDistanceThreshold;
  const bool fast = plane_box_unbounded_ && distance == 0 && compound->getDynamicAabbTree() &&
                    finite_and_near(compound_wrap->getWorldTransform()) &&
                    finite_and_near(plane_wrap->getWorldTransform());
  if (fast) {
    // Every tree node and child box meets the plane's unbounded box and no child pair is
    // removed; a hull child that keeps no contact and is out of reach is skipped.
    const auto* plane = static_cast<const btStaticPlaneShape*>(plane_wrap->getCollisionShape());
    const btTransform& pw = plane_wrap->getWorldTransform();
    const btVector3 n = pw.getBasis() * plane->getPlaneNormal();
    const btScalar offset = n.dot(pw.getOrigin()) + plane->getPlaneConstant();
    for (int k : leaf_order_) {
      const Child& c = children_[static_cast<std::size_t>(k)];
      if (c.hull && !c.hull->keeps_contacts()) {
        const btScalar height = n.dot(compound_wrap->getWorldTransform() * c.center) - offset;
        if (height - c.radius > c.hull->contact_reach() + kReachSafety) continue;
      }
      process_child(compound_wrap, plane_wrap, k, info, result, false);
    }
    return;
  }
  // General path, Bullet's rules: the plane's box in the compound's frame against the tree (or
  // every child without a tree), the child box test, then removal of child algorithms whose
  // boxes no longer meet.
  const btVector3 d(distance, distance, distance);
  if (const btDbvt* tree = compound->getDynamicAabbTree()) {
    btVector3 lo, hi;
    plane_wrap->getCollisionShape()->getAabb(compound_wrap->getWorldTransform().inverse() * plane_wrap->getWorldTransform(),
                                             lo, hi);
    const btDbvtVolume bounds = btDbvtVolume::FromMM(lo - d, hi + d);
    std::vector<const btDbvtNode*> stack;
    if (tree->m_root) stack.push_back(tree->m_root);
    while (!stack.empty()) {
      const btDbvtNode* node = stack.back();
      stack.pop_back();
      if (!Intersect(node->volume, bounds)) continue;
      if (node->isinternal()) {
        stack.push_back(node->childs[0]);
        stack.push_back(node->childs[1]);
      } else {
        process_child(compound_wrap, plane_wrap, node->dataAsInt, info, result, true);
      }
    }
  } else {
    for (int k = 0; k < compound->getNumChildShapes(); ++k) process_child(compound_wrap, plane_wrap, k, info, result, true);
  }
  for (int k = 0; k < compound->getNumChildShapes(); ++k) {
    Child& c = children_[static_cast<std::size_t>(k)];
    if (!c.algo) continue;
    btVector3 lo0, hi0, lo1, hi1;
    compound->getChildShape(k)->getAabb(compound_wrap->getWorldTransform() * compound->getChildTransform(k), lo0, hi0);
    plane_wrap->getCollisionShape()->getAabb(plane_wrap->getWorldTransform(), lo1, hi1);
    if (TestAabbAgainstAabb2(lo0, hi0, lo1, hi1)) continue;
    c.algo->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(c.algo);
    c = Child{};
  }
}

void CompoundPlaneAlgorithm::process_child(const btCollisionObjectWrapper* compound_wrap,
                                           const btCollisionObjectWrapper* plane_wrap, int k, const btDispatcherInfo& info,
                                           btManifoldResult* result, bool test_boxes) {
  const auto* compound = static_cast<const btCompoundShape*>(compound_wrap->getCollisionShape());
  const btCollisionShape* shape = compound->getChildShape(k);
  const btTransform t = compound_wrap->getWorldTransform() * compound->getChildTransform(k);
  if (test_boxes) {
    const btScalar dd = result->m_closestPointDistanceThreshold;
    btVector3 lo0, hi0, lo1, hi1;
    shape->getAabb(t, lo0, hi0);
    plane_wrap->getCollisionShape()->getAabb(plane_wrap->getWorldTransform(), lo1, hi1);
    if (!TestAabbAgainstAabb2(lo0 - btVector3(dd, dd, dd), hi0 + btVector3(dd, dd, dd), lo1, hi1)) return;
  }
  btCollisionObjectWrapper child_wrap(compound_wrap, shape, compound_wrap->getCollisionObject(), t, -1, k);
  Child& c = children_[static_cast<std::size_t>(k)];
  if (!c.algo) {
    c.algo = m_dispatcher->findAlgorithm(&child_wrap, plane_wrap, shared_manifold_, BT_CONTACT_POINT_ALGORITHMS);
    c.hull = dynamic_cast<HullPlaneAlgorithm*>(c.algo);
    if (c.hull) {  // its bounding sphere in the compound's frame, for the fast path's test
      btVector3 lo, hi;
      shape->getAabb(btTransform::getIdentity(), lo, hi);
      c.center = compound->getChildTransform(k) * (0.5 * (lo + hi));
      c.radius = (0.5 * (hi - lo)).length();
    }
  }
  process_on_compound_side(*c.algo, compound_wrap, &child_wrap, k, plane_wrap, info, result);
}

btCollisionAlgorithm* CompoundPlaneCreateFunc::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                                        const btCollisionObjectWrapper* body0,
                                                                        const btCollisionObjectWrapper* body1) {
  const auto* compound = static_cast<const btCompoundShape*>((m_swapped ? body1 : body0)->getCollisionShape());
  // Without a tree Bullet makes every child's algorithm up front; that case stays Bullet's.
  if (!compound->getDynamicAabbTree()) return fallback->CreateCollisionAlgorithm(ci, body0, body1);
  void* mem = btAlignedAlloc(sizeof(CompoundPlaneAlgorithm), 16);
  return new (mem) CompoundPlaneAlgorithm(ci, body0, body1, m_swapped);
}

bool install_compound_plane_algorithm(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                                      CompoundPlaneCreateFunc& compound_plane, CompoundPlaneCreateFunc& plane_compound) {
  compound_plane.fallback = config.getCollisionAlgorithmCreateFunc(COMPOUND_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE);
  plane_compound.fallback = config.getCollisionAlgorithmCreateFunc(STATIC_PLANE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE);
  if (!compound_plane.fallback || !plane_compound.fallback) return false;
  compound_plane.m_swapped = false;
  plane_compound.m_swapped = true;
  dispatcher.registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE, &compound_plane);
  dispatcher.registerCollisionCreateFunc(STATIC_PLANE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE, &plane_compound);
  return true;
}

}  // namespace world_detail
}  // namespace selfmodel
