// Convex hull against the ground plane: Bullet's btConvexPlaneCollisionAlgorithm with an exact
// early exit (see HullPlaneAlgorithm in world_impl.hpp).
#include <algorithm>

#include "sim/world_impl.hpp"

namespace selfmodel {
namespace world_detail {

void refresh_child_contacts(btCollisionAlgorithm& child, btManifoldArray& scratch, btManifoldResult* result) {
  child.getAllContactManifolds(scratch);
  for (int m = 0; m < scratch.size(); ++m) {
    if (!scratch[m]->getNumContacts()) continue;
    result->setPersistentManifold(scratch[m]);
    result->refreshContactPoints();
    result->setPersistentManifold(nullptr);
  }
  scratch.resize(0);
}

void process_on_compound_side(btCollisionAlgorithm& child, const btCollisionObjectWrapper* compound_wrap,
                              const btCollisionObjectWrapper* child_wrap, int k, const btCollisionObjectWrapper* other,
                              const btDispatcherInfo& info, btManifoldResult* result) {
  const bool side0 = result->getBody0Internal() == compound_wrap->getCollisionObject();
  const btCollisionObjectWrapper* keep = side0 ? result->getBody0Wrap() : result->getBody1Wrap();
  if (side0) {
    result->setBody0Wrap(child_wrap);
    result->setShapeIdentifiersA(-1, k);
  } else {
    result->setBody1Wrap(child_wrap);
    result->setShapeIdentifiersB(-1, k);
  }
  child.processCollision(child_wrap, other, info, result);
  if (side0)
    result->setBody0Wrap(keep);
  else
    result->setBody1Wrap(keep);
}

HullPlaneAlgorithm::HullPlaneAlgorithm(btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                                       const btCollisionObjectWrapper* body1, bool swapped, int perturbation_iterations,
                                       int perturbation_threshold)
    : btConvexPlaneCollisionAlgorithm(nullptr, ci, body0, body1, swapped, perturbation_iterations,
                                      perturbation_threshold),
      swapped_(swapped) {
  // The base keeps its manifold private; it reports it here once (it never changes after
  // construction), so the per-substep test below needs no allocation.
  btManifoldArray owned;
  getAllContactManifolds(owned);
  manifold_ = owned.size() == 1 ? owned[0] : nullptr;
  // The hull's bounding sphere (of its box with the margin, in the hull's frame) for the first,
  // cheaper test.
  btVector3 lo, hi;
  (swapped ? body1 : body0)->getCollisionShape()->getAabb(btTransform::getIdentity(), lo, hi);
  center_ = 0.5 * (lo + hi);
  radius_ = (0.5 * (hi - lo)).length();
}

void HullPlaneAlgorithm::processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                          const btDispatcherInfo& info, btManifoldResult* result) {
  // With no contact kept from earlier substeps and the hull out of reach, Bullet's own
  // processCollision would add no point and refresh nothing (its refresh runs only on a
  // manifold with contacts, and perturbation is off: install_hull_plane_algorithm checks it).
  if (manifold_ && manifold_->getNumContacts() == 0 && out_of_reach(body0, body1, result->m_closestPointDistanceThreshold))
    return;
  btConvexPlaneCollisionAlgorithm::processCollision(body0, body1, info, result);
}

bool HullPlaneAlgorithm::out_of_reach(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                      btScalar closest_distance) const {
  const btCollisionObjectWrapper* hull = swapped_ ? body1 : body0;
  const btCollisionObjectWrapper* plane = swapped_ ? body0 : body1;
  const auto* plane_shape = static_cast<const btStaticPlaneShape*>(plane->getCollisionShape());
  const btScalar reach = manifold_->getContactBreakingThreshold() + closest_distance + kReachSafety;
  const btVector3& n = plane_shape->getPlaneNormal();
  const btTransform& pw = plane->getWorldTransform();
  // Bullet measures the distance in the plane's frame: n . (P^-1 x) - constant. First the
  // sphere (one point transformed), then the tighter box in the plane's frame.
  const btVector3 n_world = pw.getBasis() * n;
  const btScalar center_height =
      n_world.dot(hull->getWorldTransform() * center_) - n_world.dot(pw.getOrigin()) - plane_shape->getPlaneConstant();
  if (center_height - radius_ > reach) return true;
  if (center_height + radius_ <= reach) return false;
  const btTransform hull_in_plane = pw.inverse() * hull->getWorldTransform();
  // The hull's box in the plane's frame contains every point Bullet's support query can return
  // (vertices pushed out by the margin), so its lowest corner along the normal bounds the
  // distance Bullet would compute from below.
  btVector3 lo, hi;
  hull->getCollisionShape()->getAabb(hull_in_plane, lo, hi);
  btScalar lowest = -plane_shape->getPlaneConstant();
  for (int i = 0; i < 3; ++i) lowest += std::min(n[i] * lo[i], n[i] * hi[i]);
  return lowest > reach;
}

btCollisionAlgorithm* HullPlaneCreateFunc::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                                    const btCollisionObjectWrapper* body0,
                                                                    const btCollisionObjectWrapper* body1) {
  void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(HullPlaneAlgorithm));
  return new (mem) HullPlaneAlgorithm(ci, body0, body1, m_swapped, perturbation_iterations, perturbation_threshold);
}

bool install_hull_plane_algorithm(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                                  HullPlaneCreateFunc& hull_plane, HullPlaneCreateFunc& plane_hull) {
  auto* fwd = dynamic_cast<btConvexPlaneCollisionAlgorithm::CreateFunc*>(
      config.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE));
  auto* rev = dynamic_cast<btConvexPlaneCollisionAlgorithm::CreateFunc*>(
      config.getCollisionAlgorithmCreateFunc(STATIC_PLANE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE));
  // Perturbation adds points from rotated copies of the hull, which the box test does not
  // bound: with it on (a threshold > 0), keep Bullet's algorithm as it is.
  if (!fwd || !rev || fwd->m_swapped || !rev->m_swapped || fwd->m_minimumPointsPerturbationThreshold != 0 ||
      rev->m_minimumPointsPerturbationThreshold != 0)
    return false;
  hull_plane.perturbation_iterations = fwd->m_numPerturbationIterations;
  hull_plane.perturbation_threshold = 0;
  hull_plane.m_swapped = false;
  plane_hull.perturbation_iterations = rev->m_numPerturbationIterations;
  plane_hull.perturbation_threshold = 0;
  plane_hull.m_swapped = true;
  // Every convex shape the robots are built of, where Bullet uses the same convex-plane
  // algorithm (the early exit needs only the shape's box, which bounds its support points).
  for (const int type : kConvexPlaneShapes) {
    if (config.getCollisionAlgorithmCreateFunc(type, STATIC_PLANE_PROXYTYPE) != fwd ||
        config.getCollisionAlgorithmCreateFunc(STATIC_PLANE_PROXYTYPE, type) != rev)
      continue;
    dispatcher.registerCollisionCreateFunc(type, STATIC_PLANE_PROXYTYPE, &hull_plane);
    dispatcher.registerCollisionCreateFunc(STATIC_PLANE_PROXYTYPE, type, &plane_hull);
  }
  return true;
}

}  // namespace world_detail
}  // namespace selfmodel
