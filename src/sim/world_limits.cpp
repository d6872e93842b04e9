// Joint limits: the constraint rows of a limit (LimitConstraint) and the order in which the
// limits reach Bullet's solver (World::Impl::build_limits). See world_impl.hpp for the stages.
#include <algorithm>
#include <memory>
#include <vector>

#include "sim/world_impl.hpp"

namespace selfmodel {
namespace world_detail {

int LimitConstraint::island_of(const btMultiBody* mb, int link) const {
  // All the robot's colliders are one island (IslandManager), so any of them gives it: O(1)
  // instead of the walk below, which Bullet's island sort calls for every comparison.
  if (anchor) return anchor->getIslandTag();
  for (int l = link; l >= 0; l = mb->getParent(l))
    if (mb->getLink(l).m_collider) return mb->getLink(l).m_collider->getIslandTag();
  if (mb->getBaseCollider()) return mb->getBaseCollider()->getIslandTag();
  for (int l = 0; l < mb->getNumLinks(); ++l)
    if (mb->getLink(l).m_collider) return mb->getLink(l).m_collider->getIslandTag();
  return anchor ? anchor->getIslandTag() : -1;  // every collider of a merged body is an extra one
}

void LimitConstraint::prepare_rows() {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  setPosition(0, m_bodyA->getJointPos(m_linkA) - m_lowerBound);
  setPosition(1, m_upperBound - m_bodyA->getJointPos(m_linkA));
  need_[0] = getPosition(0) <= 0;
  need_[1] = getPosition(1) <= 0;
  if (need_[1]) {  // the negated Jacobian only when the upper row exists
    const btScalar* lower_jacobian = jacobianA(0);
    const int ndof = m_bodyA->getNumDofs() + 6;
    upper_jacobian_.resize(static_cast<std::size_t>(ndof));
    for (int i = 0; i < ndof; ++i) upper_jacobian_[static_cast<std::size_t>(i)] = -lower_jacobian[i];
  }
  prepared_ = true;
}

void LimitConstraint::request_responses(ContactSolver& solver) {
  prepare_rows();
  const std::size_t ndof = static_cast<std::size_t>(m_bodyA->getNumDofs() + 6);
  for (int row = 0; row < 2; ++row) {
    if (!need_[row]) continue;
    delta_[row].resize(ndof);
    have_delta_[row] = solver.request_response(m_bodyA, m_linkA, row ? upper_jacobian_.data() : jacobianA(0),
                                               delta_[row].data());
  }
}

btScalar fill_joint_row(btMultiBody* body_a, int link_a, int link_b, btMultiBodySolverConstraint& c,
                        btMultiBodyJacobianData& data, const btScalar* jac, const btScalar* delta,
                        btScalar upper_limit) {
  c.m_multiBodyA = body_a;
  c.m_multiBodyB = nullptr;
  c.m_linkA = link_a;
  c.m_linkB = link_b;
  const btVector3 zero(0, 0, 0);
  const btVector3& origin_b = data.m_solverBodyPool->at(c.m_solverBodyIdB).getWorldTransform().getOrigin();
  const btVector3& origin_a = link_a < 0 ? body_a->getBasePos() : body_a->getLink(link_a).m_cachedWorldTransform.getOrigin();
  const btVector3 rel_pos1 = zero - origin_a, rel_pos2 = zero - origin_b;
  const int ndof = body_a->getNumDofs() + 6;
  c.m_deltaVelAindex = body_a->getCompanionId();
  if (c.m_deltaVelAindex < 0) {
    c.m_deltaVelAindex = data.m_deltaVelocities.size();
    body_a->setCompanionId(c.m_deltaVelAindex);
    data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + ndof);
  }
  c.m_jacAindex = data.m_jacobians.size();
  data.m_jacobians.resize(c.m_jacAindex + ndof);
  data.m_deltaVelocitiesUnitImpulse.resize(c.m_jacAindex + ndof);
  for (int i = 0; i < ndof; ++i) {
    data.m_jacobians[c.m_jacAindex + i] = jac[i];
    data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex + i] = delta[i];
  }
  c.m_relpos1CrossNormal = rel_pos1.cross(zero);
  c.m_contactNormal1 = zero;
  c.m_angularComponentB = btVector3(0, 0, 0);
  c.m_relpos2CrossNormal = -rel_pos2.cross(zero);
  c.m_contactNormal2 = -zero;
  btScalar denom0 = 0.f, denom1 = 0.f, rel_vel = 0.f;
  for (int i = 0; i < ndof; ++i) denom0 += jac[i] * delta[i];
  const btScalar d = denom0 + denom1;
  c.m_jacDiagABInv = d > SIMD_EPSILON ? btScalar(1.f) / d : btScalar(0.f);
  const btScalar* velocity = body_a->getVelocityVector();
  for (int i = 0; i < ndof; ++i) rel_vel += velocity[i] * jac[i];
  c.m_friction = 0.f;
  c.m_appliedImpulse = 0.f;
  c.m_appliedPushImpulse = 0.f;
  c.m_cfm = 0.f;
  c.m_lowerLimit = 0;
  c.m_upperLimit = upper_limit;
  return rel_vel;
}

void LimitConstraint::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                           const btContactSolverInfo& info) {
  if (!prepared_) prepare_rows();
  prepared_ = false;
  const bool need[2] = {need_[0], need_[1]};
  const bool have_delta[2] = {have_delta_[0], have_delta_[1]};
  have_delta_[0] = have_delta_[1] = false;
  if (!need[0] && !need[1]) return;
  // Cost: the base class fills each row against body A *and* body B, which are the same
  // multibody, with one of the two Jacobians zero, so it runs two O(links) unit-impulse
  // responses (calcAccelerationDeltasMultiDof) per row. Here a row is filled against body A
  // only (B = the solver's fixed body, which contributes exactly 0) with the row's nonzero
  // Jacobian (+e_dof lower, -e_dof upper). Every number the solver uses is bit-identical to
  // the base class (replayed trajectories byte-identical on all ten fidelity runs); only the
  // signs of zero terms can differ. The unit response comes from ContactSolver's lane pass
  // when it computed it (fill_joint_row), else from Bullet's fillMultiBodyConstraint.
  btScalar* lower_jacobian = jacobianA(0);
  const btVector3 zero(0, 0, 0);
  btMultiBody* const body_b = m_bodyB;
  for (int row = 0; row < 2; ++row) {
    if (!need[row]) continue;
    btMultiBodySolverConstraint& c = rows.expandNonInitializing();
    c.m_solverBodyIdA = -1;
    c.m_solverBodyIdB = data.m_fixedBodyId;
    c.m_orgConstraint = this;
    c.m_orgDofIndex = row;
    m_bodyB = nullptr;
    btScalar* jac = row ? upper_jacobian_.data() : lower_jacobian;
    const btScalar rel_vel = have_delta[row] ? fill_joint_row(m_bodyA, m_linkA, m_linkB, c, data, jac,
                                                              delta_[row].data(), m_maxAppliedImpulse)
                                             : fillMultiBodyConstraint(c, data, jac, nullptr, zero, zero, zero, zero, 0,
                                                                       info, 0, m_maxAppliedImpulse);
    m_bodyB = body_b;
    // Row-to-link force write-back is unused (no joint feedback); zero as the A+B pair summed to.
    c.m_contactNormal1.setZero();
    c.m_contactNormal2.setZero();
    c.m_relpos1CrossNormal.setZero();
    c.m_relpos2CrossNormal.setZero();
    c.m_angularComponentA.setZero();
    c.m_angularComponentB.setZero();
    const btScalar penetration = getPosition(row);  // <= 0 here
    const bool split = info.m_splitImpulse && penetration <= info.m_splitImpulsePenetrationThreshold;
    const btScalar erp = split ? info.m_erp2 : info.m_erp;
    const btScalar penetration_impulse = -penetration * erp / info.m_timeStep * c.m_jacDiagABInv;
    const btScalar velocity_impulse = -rel_vel * c.m_jacDiagABInv;
    if (!split) {
      c.m_rhs = penetration_impulse + velocity_impulse;
      c.m_rhsPenetration = 0;
    } else {
      c.m_rhs = velocity_impulse;
      c.m_rhsPenetration = penetration_impulse;
    }
  }
}

}  // namespace world_detail

namespace {

constexpr double kNoLimit = 1000;  // a joint range reaching +-1000 (m or rad) is no limit

// The order in which btMultiBodyDynamicsWorld hands k multibody constraints of one island to
// the solver: it quicksorts them by island id with btAlignedObjectArray::quickSort, which is
// not stable, so equal keys come out permuted. Element i of the result is the insertion index
// of the constraint the solver sees i-th. Computed with Bullet's own sort.
std::vector<int> solver_order_permutation(int k) {
  btAlignedObjectArray<int> a;
  for (int i = 0; i < k; ++i) a.push_back(i);
  a.quickSort([](int, int) { return false; });  // every constraint has the same island id
  std::vector<int> out(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) out[static_cast<std::size_t>(i)] = a[i];
  return out;
}

// `items` in the order the solver would see them had they been inserted in this order.
std::vector<int> solver_order(const std::vector<int>& items) {
  const std::vector<int> perm = solver_order_permutation(static_cast<int>(items.size()));
  std::vector<int> out;
  for (int i : perm) out.push_back(items[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace

using namespace world_detail;

void World::Impl::build_limits() {
  const auto& joints = model->joints;
  const int n = static_cast<int>(model->links.size()) - 1;
  // Joint limits. The solver visits the constraints in the order Bullet's (unstable) quicksort
  // by island id leaves them in; with one island that order is a fixed permutation of the
  // insertion order that depends only on their number, and it matters at round-off level
  // whenever several limits act at once (which then grows chaotically). PyBullet's world holds
  // more constraints than ours: the importer adds the limits (link order) and then
  // createJointMotors adds one btMultiBodyJointMotor per 1-DoF joint, root joints included.
  // Under torque control their max impulse is 0, so they never act, and we do not create
  // them; but they shift the permutation. `virtual_order` models PyBullet's list (limit ids,
  // -1 for a motor) and the real limits are inserted so that they reach the solver in the
  // same relative order as in PyBullet. Measured: Hopper A then matches to 3e-8 through step
  // 50 (was 4e-4), Humanoid A to 6e-7 through step 30 (was 1e-2), Ant B 5e-8 in steps 11-20
  // (was 2e-5); see docs/robots.md.
  std::vector<int> virtual_order;
  for (int l = 1; l <= n; ++l) {
    const auto& j = joints[l - 1];
    if (!j.limited || j.type == JointType::kFixed) continue;
    // URDF cannot say "unlimited prismatic"; the planar robots' root slides carry +-1000 m
    // (PyBullet: no limit). Such a limit can never act, and its two rows cost a unit-impulse
    // response every substep, so ranges reaching +-kNoLimit count as unlimited.
    if (j.lower <= -kNoLimit && j.upper >= kNoLimit) continue;
    virtual_order.push_back(l);
  }
  for (int l = 1; l <= n; ++l)
    if (joints[l - 1].type != JointType::kFixed) virtual_order.push_back(-1);  // PyBullet's motor
  std::vector<int> wanted = solver_order(virtual_order);
  wanted.erase(std::remove(wanted.begin(), wanted.end(), -1), wanted.end());
  const std::vector<int> perm = solver_order_permutation(static_cast<int>(wanted.size()));
  std::vector<int> insert(wanted.size());
  for (std::size_t i = 0; i < wanted.size(); ++i) insert[static_cast<std::size_t>(perm[i])] = wanted[i];
  for (int l : insert) {
    const auto& j = joints[l - 1];
    auto c = std::make_unique<LimitConstraint>(mb.get(), body_of[l] - 1, j.lower, j.upper);
    c->setMaxAppliedImpulse(100);
    c->anchor = colliders.empty() ? nullptr : colliders.front().get();
    world->addMultiBodyConstraint(c.get());
    limits.push_back(std::move(c));
  }
}

}  // namespace selfmodel
