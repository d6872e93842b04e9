// Collision shapes of a link (see shapes.hpp).
#include "sim/shapes.hpp"

namespace selfmodel {

namespace {


constexpr double kUrdfMargin = 0.001;  // PyBullet's gUrdfDefaultCollisionMargin

// PyBullet's <cylinder> without URDF_USE_IMPLICIT_CYLINDER: 32 points on each end circle.
std::unique_ptr<btCollisionShape> cylinder_hull(double radius, double length) {
  btAlignedObjectArray<btVector3> vertices;
  const int steps = 32;
  const double half = 0.5 * length;
  for (int i = 0; i < steps; ++i) {
    const double a = SIMD_2_PI * double(float(i) / steps);  // PyBullet: float(i) / numSteps
    btVector3 v(radius * btSin(a), radius * btCos(a), half);
    vertices.push_back(v);
    v[2] = -half;
    vertices.push_back(v);
  }
  auto hull = std::make_unique<btConvexHullShape>(&vertices[0].x(), vertices.size(), int(sizeof(btVector3)));
  hull->setMargin(kUrdfMargin);
  hull->recalcLocalAabb();
  hull->optimizeConvexHull();
  return hull;
}

// A mesh's convex hull, margin 0.001, as PyBullet's URDF importer builds it. Both of its paths
// run optimizeConvexHull, which replaces the points by btConvexHullComputer's vertices: those are
// snapped to a grid of 1/10216 of the points' extent per axis, so they differ from the file's
// points by up to that much. The hull's cached AABB (the compound's AABB, hence the link's
// inertia under `inertia: collision`, and the contact breaking threshold) depends on when it is
// computed: PyBullet's OBJ path (createConvexHullFromShapes) computes it from the file's points
// before optimizing and never again; its STL and DAE path computes it after optimizing, from the
// snapped vertices. `obj` selects the first. (With the AABB recomputed after optimizing for OBJ
// too, as before 2026-12-18, Laikago's upper legs had inertias 2e-5 off and sequence B deviated
// by 5.7e-5 in steps 1-10 instead of 4e-8.)
std::unique_ptr<btConvexHullShape> mesh_hull(const std::vector<std::array<double, 3>>& points, bool obj) {
  auto hull = std::make_unique<btConvexHullShape>();
  hull->setMargin(kUrdfMargin);
  for (const auto& p : points) hull->addPoint(bv(p), false);
  hull->recalcLocalAabb();
  hull->optimizeConvexHull();
  if (!obj) hull->recalcLocalAabb();
  return hull;
}

}  // namespace

std::unique_ptr<btCompoundShape> build_link_compound(const LinkDesc& desc,
                                                     std::vector<std::unique_ptr<btCollisionShape>>& owned) {
  const btTransform inv_inertial = btTransform(bq(desc.inertial_quat), bv(desc.inertial_xyz)).inverse();
  auto compound = std::make_unique<btCompoundShape>();
  for (const auto& s : desc.shapes) {
    const btTransform origin(bq(s.quat), bv(s.xyz));
    std::unique_ptr<btCollisionShape> shape;
    btTransform child = inv_inertial * origin;
    switch (s.kind) {
      case ShapeDesc::Kind::kSphere: shape = std::make_unique<btSphereShape>(s.radius); break;
      case ShapeDesc::Kind::kBox:
        shape = std::make_unique<btBoxShape>(bv(s.half_extents));
        shape->setMargin(0.001);
        break;
      case ShapeDesc::Kind::kCylinder:
        shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, 0.5 * s.length));
        shape->setMargin(0.001);
        break;
      case ShapeDesc::Kind::kCylinderHull: shape = cylinder_hull(s.radius, s.length); break;
      case ShapeDesc::Kind::kCapsuleZ: shape = std::make_unique<btCapsuleShapeZ>(s.radius, s.length); break;
      case ShapeDesc::Kind::kMultiSphere: {
        // PyBullet's fromto capsule: spheres placed directly in the inertial frame.
        const btVector3 half = quatRotate(origin.getRotation(), btVector3(0, 0, 0.5 * s.length));
        const btVector3 pos[2] = {inv_inertial * (origin.getOrigin() - half), inv_inertial * (origin.getOrigin() + half)};
        const btScalar radii[2] = {s.radius, s.radius};
        shape = std::make_unique<btMultiSphereShape>(pos, radii, 2);
        child = btTransform::getIdentity();
        break;
      }
      case ShapeDesc::Kind::kMesh: {
        if (s.mesh->nested) {  // OBJ: one hull per object in a compound of its own (PyBullet)
          auto inner = std::make_unique<btCompoundShape>();
          inner->setMargin(kUrdfMargin);
          for (const auto& points : s.mesh->hulls) {
            auto hull = mesh_hull(points, true);
            inner->addChildShape(btTransform::getIdentity(), hull.get());
            owned.push_back(std::move(hull));
          }
          shape = std::move(inner);
        } else {
          shape = mesh_hull(s.mesh->hulls.front(), false);
        }
        break;
      }
    }
    compound->addChildShape(child, shape.get());
    owned.push_back(std::move(shape));
  }
  return compound;
}

std::array<double, 3> collision_inertia(const LinkDesc& desc, double mass) {
  std::vector<std::unique_ptr<btCollisionShape>> owned;
  auto compound = build_link_compound(desc, owned);
  compound->setMargin(kUrdfMargin);  // PyBullet's link compound
  // PyBullet's URDF2Bullet uses a compound's only child directly when it sits at the identity,
  // and takes the inertia from that shape (a sphere's is then 2/5 m r^2, not its AABB box's).
  const btCollisionShape* shape = compound.get();
  if (compound->getNumChildShapes() == 1 && compound->getChildTransform(0) == btTransform::getIdentity())
    shape = compound->getChildShape(0);
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(mass, inertia);
  return {inertia.x(), inertia.y(), inertia.z()};
}

}  // namespace selfmodel
