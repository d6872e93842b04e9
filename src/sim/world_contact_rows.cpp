// ContactSolver: a point's contact rows built side by side (see world_contact_rows.hpp). Compiled
// without FMA contraction and SLP vectorization (CMakeLists.txt): each lane's products and sums are
// separate IEEE operations in the order written, which is the order of Bullet 3.24's scalar
// code, so every row and unit response has Bullet's bits (tests/sim/contact_rows_test.cpp).
#pragma GCC diagnostic ignored "-Wpsabi"  // vector arguments only between inline helpers here
#include "sim/world_contact_rows.hpp"

#include "sim/world_impl.hpp"  // LimitConstraint

#include <algorithm>
#include <cstddef>

namespace selfmodel {
namespace world_detail {

thread_local bool ContactSolver::use_bullet_rows = false;
thread_local std::vector<double>* ContactSolver::row_log = nullptr;
thread_local long ContactSolver::lane_points = 0;
thread_local long ContactSolver::lane_responses = 0;

namespace {

// btMultiBody keeps the articulated-body caches the unit response reads private; an explicit
// instantiation may name private members, and the friend it defines hands out the pointer.
template <class Tag, typename Tag::type Member>
struct Expose {
  friend typename Tag::type member(Tag) { return Member; }
};
#define SELFMODEL_EXPOSE(Tag, Type, Name)                 \
  struct Tag {                                            \
    using type = Type btMultiBody::*;                     \
    friend type member(Tag);                              \
  };                                                      \
  template struct Expose<Tag, &btMultiBody::Name>
SELFMODEL_EXPOSE(RealBuf, btAlignedObjectArray<btScalar>, m_realBuf);
SELFMODEL_EXPOSE(VectorBuf, btAlignedObjectArray<btVector3>, m_vectorBuf);
SELFMODEL_EXPOSE(MatrixBuf, btAlignedObjectArray<btMatrix3x3>, m_matrixBuf);
SELFMODEL_EXPOSE(InertiaTopLeft, btMatrix3x3, m_cachedInertiaTopLeft);
SELFMODEL_EXPOSE(InertiaTopRight, btMatrix3x3, m_cachedInertiaTopRight);
SELFMODEL_EXPOSE(InertiaLowerLeft, btMatrix3x3, m_cachedInertiaLowerLeft);
SELFMODEL_EXPOSE(InertiaLowerRight, btMatrix3x3, m_cachedInertiaLowerRight);
SELFMODEL_EXPOSE(InertiaValid, bool, m_cachedInertiaValid);
#undef SELFMODEL_EXPOSE

inline Lanes all(btScalar s) { return Lanes{s, s, s, s}; }
inline LaneVec3 add(const LaneVec3& a, const LaneVec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline LaneVec3 neg(const LaneVec3& a) { return {-a.x, -a.y, -a.z}; }
inline LaneVec3 scaled(const btVector3& v, Lanes s) { return {all(v.x()) * s, all(v.y()) * s, all(v.z()) * s}; }
// btVector3::dot, (x + y) + z, with a shared right operand.
inline Lanes dot(const LaneVec3& a, const btVector3& b) { return a.x * all(b.x()) + a.y * all(b.y()) + a.z * all(b.z()); }
// btVector3::cross with a shared left operand.
inline LaneVec3 cross(const btVector3& a, const LaneVec3& b) {
  return {all(a.y()) * b.z - all(a.z()) * b.y, all(a.z()) * b.x - all(a.x()) * b.z, all(a.x()) * b.y - all(a.y()) * b.x};
}
// btMatrix3x3 * btVector3 (row dot vector) and its transpose (column dot vector).
inline LaneVec3 mul(const btMatrix3x3& m, const LaneVec3& v) {
  return {dot(v, m[0]), dot(v, m[1]), dot(v, m[2])};
}
inline LaneVec3 mul_transposed(const btMatrix3x3& m, const LaneVec3& v) {
  return {all(m[0].x()) * v.x + all(m[1].x()) * v.y + all(m[2].x()) * v.z,
          all(m[0].y()) * v.x + all(m[1].y()) * v.y + all(m[2].y()) * v.z,
          all(m[0].z()) * v.x + all(m[1].z()) * v.y + all(m[2].z()) * v.z};
}
inline LaneVec3 zero3() { return {all(0), all(0), all(0)}; }

}  // namespace

// The multibody's entry, made on first use in a row construction (a reference valid until the
// next multibody's entry is made).
const ContactSolver::Body& ContactSolver::body(const btMultiBody* mb) {
  for (const Body& b : bodies_)
    if (b.mb == mb) return b;
  Body b;
  b.mb = mb;
  b.usable = mb->getNumLinks() > 0;
  for (int i = 0; i < mb->getNumLinks() && b.usable; ++i) b.usable = !mb->isLinkKinematic(i);
  b.base_static = mb->isBaseStaticOrKinematic();
  b.inertia_valid = mb->*member(InertiaValid());
  if (b.usable && !b.base_static && b.inertia_valid) {
    // btMultiBody::solveImatrix's inverse of the base's articulated inertia, same operations.
    const btMatrix3x3& top_left = mb->*member(InertiaTopLeft());
    const btMatrix3x3& lower_left = mb->*member(InertiaLowerLeft());
    const btMatrix3x3& lower_right = mb->*member(InertiaLowerRight());
    const btMatrix3x3 b_inv = (mb->*member(InertiaTopRight())).inverse() * -1.f;
    btMatrix3x3 tmp = lower_right * b_inv;
    b.inv_upper_right = (tmp * top_left + lower_left).inverse();
    tmp = b.inv_upper_right * lower_right;
    b.inv_upper_left = tmp * b_inv;
    b.inv_lower_right = b.inv_upper_left.transpose();
    tmp = top_left * b.inv_upper_left;
    tmp[0][0] -= 1.0;
    tmp[1][1] -= 1.0;
    tmp[2][2] -= 1.0;
    b.inv_lower_left = b_inv * tmp;
  }
  bodies_.push_back(b);
  return bodies_.back();
}

// btMultiBody::fillConstraintJacobianMultiDof for a contact (no angular part) in up to four
// directions at once: jac[0..6+dofs). The point's local frames are shared by the lanes.
void ContactSolver::fill_jacobians(const btMultiBody& mb, int link, const btVector3& point, const LaneVec3& dir,
                                   Lanes* jac) {
  const int num_links = mb.getNumLinks();
  const int dofs = mb.getNumDofs();
  const btVector3 p_world = point - mb.getBasePos();
  // The frames' rotations as the articulated-body pass of this substep stored them, the same
  // btMatrix3x3(quaternion) of the same quaternions that Bullet's walk computes anew.
  const btMatrix3x3* rot_from_parent = &(mb.*member(MatrixBuf()))[0];
  const btMatrix3x3& rot0 = rot_from_parent[0];
  const btVector3 zero(0, 0, 0);
  const LaneVec3 pxn = cross(p_world, dir);
  jac[0] = pxn.x + all(zero.x());
  jac[1] = pxn.y + all(zero.y());
  jac[2] = pxn.z + all(zero.z());
  jac[3] = dir.x;
  jac[4] = dir.y;
  jac[5] = dir.z;
  p_local_[0] = rot0 * p_world;
  n_local_[0] = mul(rot0, dir);
  n_ang_local_[0] = rot0 * zero;
  for (int i = 6; i < 6 + dofs; ++i) jac[i] = all(0);
  if (num_links == 0 || link < 0) return;

  path_.clear();
  for (int l = link; l != -1; l = mb.getLink(l).m_parent) path_.push_back(l);
  for (auto it = path_.rbegin(); it != path_.rend(); ++it) {
    const int i = *it;
    const btMultibodyLink& L = mb.getLink(i);
    const std::size_t at = static_cast<std::size_t>(i + 1), from = static_cast<std::size_t>(L.m_parent + 1);
    const btMatrix3x3& mtx = rot_from_parent[at];
    n_local_[at] = mul(mtx, n_local_[from]);
    n_ang_local_[at] = mtx * n_ang_local_[from];
    p_local_[at] = mtx * p_local_[from] - L.m_cachedRVector;
    const LaneVec3& n = n_local_[at];
    const btVector3& p = p_local_[at];
    Lanes* r = &results_[static_cast<std::size_t>(L.m_dofOffset)];
    switch (L.m_jointType) {
      case btMultibodyLink::eRevolute:
        r[0] = dot(n, L.getAxisTop(0).cross(p) + L.getAxisBottom(0));
        r[0] += all(n_ang_local_[at].dot(L.getAxisTop(0)));
        break;
      case btMultibodyLink::ePrismatic:
        r[0] = dot(n, L.getAxisBottom(0));
        break;
      case btMultibodyLink::eSpherical:
        for (int k = 0; k < 3; ++k) r[k] = dot(n, L.getAxisTop(k).cross(p) + L.getAxisBottom(k));
        for (int k = 0; k < 3; ++k) r[k] += all(n_ang_local_[at].dot(L.getAxisTop(k)));
        break;
      case btMultibodyLink::ePlanar:
        r[0] = dot(n, L.getAxisTop(0).cross(p));
        r[1] = dot(n, L.getAxisBottom(1));
        r[2] = dot(n, L.getAxisBottom(2));
        break;
      default:
        break;
    }
  }
  for (int l : path_) {
    const btMultibodyLink& L = mb.getLink(l);
    for (int d = 0; d < L.m_dofCount; ++d)
      jac[6 + L.m_dofOffset + d] = results_[static_cast<std::size_t>(L.m_dofOffset + d)];
  }
}

// btMultiBody::calcAccelerationDeltasMultiDof of the lanes of f (6 + dofs) into out, for a body
// without kinematic links; lane k's force acts on links[k] and its ancestors only (count lanes, or
// one link for all). A link off every lane's path to the root whose parent is a link is skipped in
// the downward pass: its force, Y and D^-1 Y are +0, so its contribution to the parent is a
// signed zero, and the parent's sum (begun at +0, so never -0) is unchanged by it; children of
// the base are not skipped (the base's sum starts from the rotated force, which may be -0).
void ContactSolver::unit_responses(const Body& b, const int* links, int count, const Lanes* f, Lanes* out) {
  const btMultiBody& mb = *b.mb;
  const int num_links = mb.getNumLinks();
  const int dofs = mb.getNumDofs();
  const btMatrix3x3* rot_from_parent = &(mb.*member(MatrixBuf()))[0];
  const btVector3* h = dofs > 0 ? &(mb.*member(VectorBuf()))[0] : nullptr;  // h[2k] top, h[2k+1] bottom
  const btScalar* inv_d = dofs > 0 ? &(mb.*member(RealBuf()))[6 + dofs] : nullptr;
  std::fill(on_path_.begin(), on_path_.end(), 0);
  for (int k = 0; k < count; ++k)
    for (int l = links[k]; l != -1 && !on_path_[static_cast<std::size_t>(l)]; l = mb.getLink(l).m_parent)
      on_path_[static_cast<std::size_t>(l)] = 1;

  if (b.base_static) {
    force_[0] = {zero3(), zero3()};
  } else {
    const LaneVec3 top = {-f[3], -f[4], -f[5]}, bottom = {-f[0], -f[1], -f[2]};
    force_[0] = {mul(rot_from_parent[0], top), mul(rot_from_parent[0], bottom)};
  }
  for (int i = 0; i < num_links; ++i) force_[static_cast<std::size_t>(i + 1)] = {zero3(), zero3()};

  Lanes inv_d_y[6];
  for (int i = num_links - 1; i >= 0; --i) {
    const btMultibodyLink& L = mb.getLink(i);
    const int off = L.m_dofOffset, n = L.m_dofCount;
    if (!on_path_[static_cast<std::size_t>(i)] && L.m_parent != -1) {
      for (int d = 0; d < n; ++d) y_[static_cast<std::size_t>(off + d)] = all(0);
      continue;
    }
    const btMatrix3x3& rot = rot_from_parent[i + 1];
    const LaneSpatial& z = force_[static_cast<std::size_t>(i + 1)];
    for (int d = 0; d < n; ++d)
      y_[static_cast<std::size_t>(off + d)] =
          f[6 + off + d] - (dot(z.top, L.m_axes[d].m_bottomVec) + dot(z.bottom, L.m_axes[d].m_topVec));
    const btScalar* inv_di = &inv_d[off * off];
    for (int d = 0; d < n; ++d) {
      inv_d_y[d] = all(0);
      for (int d2 = 0; d2 < n; ++d2) inv_d_y[d] += all(inv_di[d * n + d2]) * y_[static_cast<std::size_t>(off + d2)];
    }
    LaneSpatial t = z;
    for (int d = 0; d < n; ++d) {
      t.top = add(t.top, scaled(h[2 * (off + d)], inv_d_y[d]));
      t.bottom = add(t.bottom, scaled(h[2 * (off + d) + 1], inv_d_y[d]));
    }
    LaneSpatial& parent = force_[static_cast<std::size_t>(L.m_parent + 1)];
    parent.top = add(parent.top, mul_transposed(rot, t.top));
    parent.bottom = add(parent.bottom, mul_transposed(rot, add(t.bottom, cross(L.m_cachedRVector, t.top))));
  }

  if (b.base_static) {
    accel_[0] = {zero3(), zero3()};
  } else if (!b.inertia_valid) {
    accel_[0] = {neg(zero3()), neg(zero3())};  // -(solveImatrix's zero result)
  } else {
    const LaneSpatial& z = force_[0];  // getLinear() is top, getAngular() bottom
    const LaneVec3 vtop = add(mul(b.inv_upper_left, z.top), mul(b.inv_upper_right, z.bottom));
    const LaneVec3 vbot = add(mul(b.inv_lower_left, z.top), mul(b.inv_lower_right, z.bottom));
    accel_[0] = {neg(vtop), neg(vbot)};
  }
  Lanes y_minus_ha[6];
  for (int i = 0; i < num_links; ++i) {
    const btMultibodyLink& L = mb.getLink(i);
    const int off = L.m_dofOffset, n = L.m_dofCount;
    const btMatrix3x3& rot = rot_from_parent[i + 1];
    const LaneSpatial& in = accel_[static_cast<std::size_t>(L.m_parent + 1)];
    LaneSpatial& a = accel_[static_cast<std::size_t>(i + 1)];
    a.top = mul(rot, in.top);
    a.bottom = add(neg(cross(L.m_cachedRVector, a.top)), mul(rot, in.bottom));
    for (int d = 0; d < n; ++d)
      y_minus_ha[d] = y_[static_cast<std::size_t>(off + d)] -
                      (dot(a.bottom, h[2 * (off + d)]) + dot(a.top, h[2 * (off + d) + 1]));
    const btScalar* inv_di = &inv_d[off * off];
    for (int row = 0; row < n; ++row) {
      Lanes c = all(0);
      for (int k = 0; k < n; ++k) c += all(inv_di[row * n + k]) * y_minus_ha[k];
      out[6 + off + row] = c;
    }
    for (int d = 0; d < n; ++d) {
      a.top = add(a.top, scaled(L.m_axes[d].m_topVec, out[6 + off + d]));
      a.bottom = add(a.bottom, scaled(L.m_axes[d].m_bottomVec, out[6 + off + d]));
    }
  }
  const LaneVec3 omegadot = mul_transposed(rot_from_parent[0], accel_[0].top);
  const LaneVec3 vdot = mul_transposed(rot_from_parent[0], accel_[0].bottom);
  out[0] = omegadot.x, out[1] = omegadot.y, out[2] = omegadot.z;
  out[3] = vdot.x, out[4] = vdot.y, out[5] = vdot.z;
}

// The manifolds the lane path covers: the robot on side A, against a body without a rigid body
// (the ground) or a multibody (itself); no rolling or spinning friction, no kinematic link, and
// none of the solver modes whose extra steps (articulated warm starting, cached friction
// directions) it leaves out.
bool ContactSolver::lane_path_applies(btPersistentManifold* manifold, const btContactSolverInfo& info) {
  if (use_bullet_rows) return false;
  if (info.m_solverMode & (SOLVER_USE_ARTICULATED_WARMSTARTING | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING)) return false;
  const auto* fa = btMultiBodyLinkCollider::upcast(manifold->getBody0());
  const auto* fb = btMultiBodyLinkCollider::upcast(manifold->getBody1());
  if (!fa || !body(fa->m_multiBody).usable) return false;
  if (fb) {
    if (!body(fb->m_multiBody).usable) return false;
  } else {
    btCollisionObject* other = const_cast<btCollisionObject*>(manifold->getBody1());
    const int id = getOrInitSolverBody(*other, info.m_timeStep);  // as Bullet's conversion does first
    if (m_tmpSolverBodyPool[id].m_originalBody) return false;
  }
  for (int j = 0; j < manifold->getNumContacts(); ++j) {
    const btManifoldPoint& cp = manifold->getContactPoint(j);
    if (cp.m_combinedSpinningFriction > 0 || cp.m_combinedRollingFriction > 0) return false;
  }
  return true;
}

void ContactSolver::size_scratch(const btMultiBody& mb) {
  const std::size_t dofs = static_cast<std::size_t>(mb.getNumDofs() + 6);
  const std::size_t links1 = static_cast<std::size_t>(mb.getNumLinks() + 1);
  if (y_.size() < dofs) y_.resize(dofs), results_.resize(dofs);
  if (n_local_.size() < links1) {
    n_local_.resize(links1), p_local_.resize(links1), n_ang_local_.resize(links1);
    force_.resize(links1), accel_.resize(links1), on_path_.resize(links1);
  }
}

namespace {
// One side of a contact row that is a multibody: its Jacobian lanes are along +n (side A) or
// -n (side B) at that side's point.
struct Side {
  btMultiBody* mb = nullptr;
  int link = -1, ndof = 0, vel_index = -1;
  const btScalar* velocity = nullptr;
  btVector3 origin;  // the link's (or base's) world position, for the row's torque arm
};

// What the rows of one contact point share: its sides, the solver body and origin of a side B
// that is not a multibody, where the point's Jacobians start in the solver's arrays, and the
// lane sums jac . delta per side (denominators) and velocity . jac (both sides).
struct PointRows {
  const Side* side = nullptr;  // [2]; side[1] only if two_sided
  bool two_sided = false;
  int id_b = -1;
  btVector3 static_origin;
  int ndof_ab = 0, jac_index = 0, friction_index = 0;
  const Lanes* denom = nullptr;  // [2]
  Lanes rel_vel;
};

// Row r (0: normal, 1-2: friction along n) of point cp: the fields convertMultiBodyContact sets,
// then setupMultiBodyContactConstraint's, in Bullet's operations. `restitution`: Bullet's
// restitutionCurve of the normal row's velocity (unused for friction rows); `friction_rows`: the
// friction array's size when the row is set up (the normal row's m_frictionIndex).
void setup_contact_row(btMultiBodySolverConstraint& c, btManifoldPoint& cp, int r, const btVector3& n,
                       const PointRows& p, const btContactSolverInfo& info, btScalar restitution_curve,
                       int friction_rows) {
  const bool friction = r > 0;
  const Side* side = p.side;
  c.m_orgConstraint = nullptr;
  c.m_orgDofIndex = -1;
  if (friction) c.m_frictionIndex = p.friction_index;
  c.m_solverBodyIdA = -1;
  c.m_solverBodyIdB = p.id_b;
  c.m_multiBodyA = side[0].mb;
  c.m_linkA = side[0].link;
  c.m_multiBodyB = p.two_sided ? side[1].mb : nullptr;
  if (p.two_sided) c.m_linkB = side[1].link;
  c.m_originalContactPoint = &cp;

  // setupMultiBodyContactConstraint from here on.
  const btScalar relaxation = info.m_sor;
  btScalar cfm, erp;
  if (friction) {
    cfm = info.m_frictionCFM;
    erp = info.m_frictionERP;
  } else {
    cfm = info.m_globalCfm;
    erp = info.m_erp2;
    if ((cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) || (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_ERP)) {
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) cfm = cp.m_contactCFM;
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_ERP) erp = cp.m_contactERP;
    } else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) {
      btScalar d = info.m_timeStep * cp.m_combinedContactStiffness1 + cp.m_combinedContactDamping1;
      if (d < SIMD_EPSILON) d = SIMD_EPSILON;
      cfm = btScalar(1) / d;
      erp = (info.m_timeStep * cp.m_combinedContactStiffness1) / d;
    }
  }
  cfm *= btScalar(1) / info.m_timeStep;
  const btVector3 rel_pos1 = cp.getPositionWorldOnA() - side[0].origin;
  const btVector3 rel_pos2 = cp.getPositionWorldOnB() - (p.two_sided ? side[1].origin : p.static_origin);
  c.m_deltaVelAindex = side[0].vel_index;
  c.m_jacAindex = p.jac_index + r * p.ndof_ab;
  c.m_relpos1CrossNormal = rel_pos1.cross(n);
  c.m_contactNormal1 = n;
  if (p.two_sided) {
    c.m_deltaVelBindex = side[1].vel_index;
    c.m_jacBindex = p.jac_index + r * p.ndof_ab + side[0].ndof;
  }
  c.m_relpos2CrossNormal = -rel_pos2.cross(n);
  c.m_contactNormal2 = -n;
  if (!p.two_sided) c.m_angularComponentB = btVector3(0, 0, 0);
  const btScalar d = p.denom[0][r] + (p.two_sided ? p.denom[1][r] : btScalar(0.f)) + cfm;
  c.m_jacDiagABInv = d > SIMD_EPSILON ? relaxation / d : btScalar(0.f);

  btScalar restitution = 0.f, distance = 0;
  if (!friction)
    distance = cp.getDistance() + info.m_linearSlop;
  else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR)
    distance = (cp.getPositionWorldOnA() - cp.getPositionWorldOnB()).dot(n);
  const btScalar vel = p.rel_vel[r];
  c.m_friction = cp.m_combinedFriction;
  if (!friction) {
    restitution = restitution_curve;
    if (restitution <= btScalar(0.)) restitution = 0.f;
  }
  btScalar positional_error = 0.f, velocity_error = restitution - vel;
  if (friction || !(distance > 0)) {
    positional_error = -distance * erp / info.m_timeStep;
  } else {
    positional_error = 0;
    velocity_error -= distance / info.m_timeStep;
  }
  const btScalar penetration_impulse = positional_error * c.m_jacDiagABInv;
  const btScalar velocity_impulse = velocity_error * c.m_jacDiagABInv;
  c.m_rhs = penetration_impulse + velocity_impulse;
  c.m_rhsPenetration = 0.f;
  c.m_lowerLimit = friction ? -c.m_friction : 0;
  c.m_upperLimit = friction ? c.m_friction : 1e10f;
  c.m_cfm = cfm * c.m_jacDiagABInv;
  c.m_appliedImpulse = 0.f;
  c.m_appliedPushImpulse = 0.f;
  if (!friction) c.m_frictionIndex = friction_rows;
}
}  // namespace

// btMultiBodyConstraintSolver::convertMultiBodyContact and the setupMultiBodyContactConstraint
// of its rows, for the manifolds lane_path_applies to: the normal row (lane 0) and the friction
// rows (lanes 1, 2) of a point share one Jacobian walk and one unit-response pass per side.
void ContactSolver::convert_manifold(btPersistentManifold* manifold, const btContactSolverInfo& info) {
  auto* obj0 = const_cast<btCollisionObject*>(manifold->getBody0());
  auto* obj1 = const_cast<btCollisionObject*>(manifold->getBody1());
  const auto* fc_a = btMultiBodyLinkCollider::upcast(obj0);
  const auto* fc_b = btMultiBodyLinkCollider::upcast(obj1);
  Side side[2];
  const int sides = fc_b ? 2 : 1;
  for (int k = 0; k < sides; ++k) {
    const btMultiBodyLinkCollider* fc = k ? fc_b : fc_a;
    Side& sd = side[k];
    sd.mb = fc->m_multiBody;
    sd.link = fc->m_link;
    sd.ndof = sd.mb->getNumDofs() + 6;
    sd.velocity = sd.mb->getVelocityVector();
    sd.origin = sd.link < 0 ? sd.mb->getBasePos() : sd.mb->getLink(sd.link).m_cachedWorldTransform.getOrigin();
    size_scratch(*sd.mb);
  }
  const int id_b = fc_b ? -1 : getOrInitSolverBody(*obj1, info.m_timeStep);
  const btVector3 static_origin = fc_b ? btVector3(0, 0, 0) : m_tmpSolverBodyPool[id_b].getWorldTransform().getOrigin();
  const int ndof_ab = side[0].ndof + (sides == 2 ? side[1].ndof : 0);
  if (jac_.size() < static_cast<std::size_t>(ndof_ab)) jac_.resize(ndof_ab), delta_.resize(ndof_ab);
  const bool two_dirs = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0;
  const int rows = two_dirs ? 3 : 2;

  for (int j = 0; j < manifold->getNumContacts(); ++j) {
    btManifoldPoint& cp = manifold->getContactPoint(j);
    if (!(cp.getDistance() <= manifold->getContactProcessingThreshold())) {
      cp.m_appliedImpulse = 0;  // Bullet resets the warm start of a point out of reach
      cp.m_prevRHS = 0;
      continue;
    }
    const int friction_index = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint* row[3];
    row[0] = &m_multiBodyNormalContactConstraints.expandNonInitializing();
    btVector3 dir[3] = {cp.m_normalWorldOnB, btVector3(0, 0, 0), btVector3(0, 0, 0)};
    // Friction directions as Bullet sets them after the normal row (which does not read them).
    btPlaneSpace1(cp.m_normalWorldOnB, cp.m_lateralFrictionDir1, cp.m_lateralFrictionDir2);
    cp.m_lateralFrictionDir1.normalize();
    cp.m_lateralFrictionDir2.normalize();
    applyAnisotropicFriction(obj0, cp.m_lateralFrictionDir1, btCollisionObject::CF_ANISOTROPIC_FRICTION);
    applyAnisotropicFriction(obj1, cp.m_lateralFrictionDir1, btCollisionObject::CF_ANISOTROPIC_FRICTION);
    dir[1] = cp.m_lateralFrictionDir1;
    if (two_dirs) {
      applyAnisotropicFriction(obj0, cp.m_lateralFrictionDir2, btCollisionObject::CF_ANISOTROPIC_FRICTION);
      applyAnisotropicFriction(obj1, cp.m_lateralFrictionDir2, btCollisionObject::CF_ANISOTROPIC_FRICTION);
      dir[2] = cp.m_lateralFrictionDir2;
    }
    const LaneVec3 lanes = {Lanes{dir[0].x(), dir[1].x(), dir[2].x(), 0}, Lanes{dir[0].y(), dir[1].y(), dir[2].y(), 0},
                            Lanes{dir[0].z(), dir[1].z(), dir[2].z(), 0}};
    // Per side: Jacobians, unit responses, the velocity slot (as the normal row claims it), and
    // the sums jac . delta (the denominators) and velocity . jac (side A's sum continued by B's).
    Lanes denom[2] = {all(0), all(0)}, rel_vel = all(0);
    for (int k = 0, at = 0; k < sides; at += side[k].ndof, ++k) {
      Side& sd = side[k];
      fill_jacobians(*sd.mb, sd.link, k ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA(), k ? neg(lanes) : lanes,
                     &jac_[at]);
      unit_responses(body(sd.mb), &sd.link, 1, &jac_[at], &delta_[at]);
      sd.vel_index = sd.mb->getCompanionId();
      if (sd.vel_index < 0) {
        sd.vel_index = m_data.m_deltaVelocities.size();
        sd.mb->setCompanionId(sd.vel_index);
        m_data.m_deltaVelocities.resize(sd.vel_index + sd.ndof);
      }
      for (int i = 0; i < sd.ndof; ++i) {
        denom[k] += jac_[at + i] * delta_[at + i];
        rel_vel += all(sd.velocity[i]) * jac_[at + i];
      }
    }
    ++lane_points;
    // Rows r = 0.. of Bullet's m_data: side A's Jacobian, then side B's, row after row.
    const int jac_index = m_data.m_jacobians.size();
    m_data.m_jacobians.resize(jac_index + rows * ndof_ab);
    m_data.m_deltaVelocitiesUnitImpulse.resize(jac_index + rows * ndof_ab);
    for (int r = 0; r < rows; ++r)
      for (int i = 0; i < ndof_ab; ++i) {
        m_data.m_jacobians[jac_index + r * ndof_ab + i] = jac_[i][r];
        m_data.m_deltaVelocitiesUnitImpulse[jac_index + r * ndof_ab + i] = delta_[i][r];
      }

    PointRows point;
    point.side = side;
    point.two_sided = fc_b != nullptr;
    point.id_b = id_b;
    point.static_origin = static_origin;
    point.ndof_ab = ndof_ab;
    point.jac_index = jac_index;
    point.friction_index = friction_index;
    point.denom = denom;
    point.rel_vel = rel_vel;
    const btScalar restitution =
        restitutionCurve(rel_vel[0], cp.m_combinedRestitution, info.m_restitutionVelocityThreshold);
    for (int r = 0; r < rows; ++r) {
      if (r > 0) row[r] = &m_multiBodyFrictionContactConstraints.expandNonInitializing();
      setup_contact_row(*row[r], cp, r, dir[r], point, info, restitution, m_multiBodyFrictionContactConstraints.size());
    }
    if (two_dirs && (info.m_solverMode & SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION))
      cp.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
  }
}

void ContactSolver::convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) {
  bodies_.clear();  // the articulated-body caches change every substep
  for (int i = 0; i < count; ++i) {
    btPersistentManifold* m = manifolds[i];
    const bool mb0 = btMultiBodyLinkCollider::upcast(m->getBody0()) != nullptr;
    const bool mb1 = btMultiBodyLinkCollider::upcast(m->getBody1()) != nullptr;
    if (!mb0 && !mb1) {
      convertContact(m, info);
    } else if (m->getNumContacts() == 0 && !use_bullet_rows) {
      // All that convertMultiBodyContact does for an empty manifold (most of Laikago's ~100):
      // the solver body of a non-multibody side, which may create the fixed body.
      if (!mb0) getOrInitSolverBody(*const_cast<btCollisionObject*>(m->getBody0()), info.m_timeStep);
      if (!mb1) getOrInitSolverBody(*const_cast<btCollisionObject*>(m->getBody1()), info.m_timeStep);
    } else if (lane_path_applies(m, info)) {
      convert_manifold(m, info);
    } else {
      convertMultiBodyContact(m, info);
    }
  }
  // The joint limits' and actuators' unit responses in lanes, then Bullet's joint-row pass (no
  // contacts), which calls their createConstraintRows with them ready.
  requests_.clear();
  if (!use_bullet_rows)
    for (int i = 0; i < m_tmpNumMultiBodyConstraints; ++i) {
      btMultiBodyConstraint* joint = m_tmpMultiBodyConstraints[i];
      if (auto* limit = dynamic_cast<LimitConstraint*>(joint))
        limit->request_responses(*this);
      else if (auto* actuator = dynamic_cast<ActuatorConstraint*>(joint))
        actuator->request_response(*this);
    }
  answer_requests();
  btMultiBodyConstraintSolver::convertContacts(manifolds, 0, info);
  if (row_log) log_rows();
}

bool ContactSolver::request_response(const btMultiBody* mb, int link, const btScalar* jac, btScalar* delta) {
  if (!body(mb).usable) return false;
  requests_.push_back({mb, link, jac, delta});
  return true;
}

// The requests four at a time (consecutive ones of one multibody share a pass).
void ContactSolver::answer_requests() {
  for (std::size_t first = 0; first < requests_.size();) {
    const btMultiBody* mb = requests_[first].mb;
    std::size_t end = first + 1;
    while (end < requests_.size() && end - first < 4 && requests_[end].mb == mb) ++end;
    const int lanes = static_cast<int>(end - first);
    const int ndof = mb->getNumDofs() + 6;
    size_scratch(*mb);
    if (jac_.size() < static_cast<std::size_t>(ndof)) jac_.resize(ndof), delta_.resize(ndof);
    int links[4];
    for (int k = 0; k < lanes; ++k) links[k] = requests_[first + k].link;
    for (int i = 0; i < ndof; ++i) {
      Lanes v = all(0);
      for (int k = 0; k < lanes; ++k) v[k] = requests_[first + k].jac[i];
      jac_[i] = v;
    }
    unit_responses(body(mb), links, lanes, jac_.data(), delta_.data());
    lane_responses += lanes;
    for (int k = 0; k < lanes; ++k)
      for (int i = 0; i < ndof; ++i) requests_[first + k].delta[i] = delta_[i][k];
    first = end;
  }
  requests_.clear();
}

void ContactSolver::log_rows() const {
  std::vector<double>& out = *row_log;
  auto put3 = [&out](const btVector3& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); };
  for (const btMultiBodyConstraintArray* rows :
       {&m_multiBodyNormalContactConstraints, &m_multiBodyFrictionContactConstraints, &m_multiBodyNonContactConstraints}) {
    out.push_back(rows->size());
    for (int i = 0; i < rows->size(); ++i) {
      const btMultiBodySolverConstraint& c = (*rows)[i];
      const bool a = c.m_multiBodyA != nullptr, b = c.m_multiBodyB != nullptr;
      out.insert(out.end(), {double(a), double(b), double(c.m_solverBodyIdA), double(c.m_solverBodyIdB),
                             double(c.m_frictionIndex)});
      if (a) out.insert(out.end(), {double(c.m_jacAindex), double(c.m_deltaVelAindex), double(c.m_linkA)});
      if (b) out.insert(out.end(), {double(c.m_jacBindex), double(c.m_deltaVelBindex), double(c.m_linkB)});
      if (!a) put3(c.m_angularComponentA);
      if (!b) put3(c.m_angularComponentB);
      put3(c.m_relpos1CrossNormal);
      put3(c.m_contactNormal1);
      put3(c.m_relpos2CrossNormal);
      put3(c.m_contactNormal2);
      out.insert(out.end(), {c.m_jacDiagABInv, c.m_rhs, c.m_rhsPenetration, c.m_cfm, c.m_lowerLimit, c.m_upperLimit,
                             c.m_friction, c.m_appliedImpulse, c.m_appliedPushImpulse});
    }
  }
  out.push_back(m_data.m_jacobians.size());
  for (int i = 0; i < m_data.m_jacobians.size(); ++i) out.push_back(m_data.m_jacobians[i]);
  for (int i = 0; i < m_data.m_deltaVelocitiesUnitImpulse.size(); ++i) out.push_back(m_data.m_deltaVelocitiesUnitImpulse[i]);
  out.push_back(m_data.m_deltaVelocities.size());
}

}  // namespace world_detail
}  // namespace selfmodel
