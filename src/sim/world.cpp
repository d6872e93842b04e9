// One robot on a ground plane in a Bullet btMultiBodyDynamicsWorld, set up as PyBullet does
// (spec §2): see docs/robots.md for the conventions.
#include "selfmodel/sim/world.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <stdexcept>
#include <string>

#include "selfmodel/core/error.hpp"
#include "sim/bullet.hpp"
#include "sim/robot_model_impl.hpp"

namespace selfmodel {

void PhysicsOptions::validate() const {
  auto bad = [](const std::string& field, const std::string& rule) {
    throw ConfigError("PhysicsOptions." + field + ": " + rule);
  };
  if (!(std::isfinite(control_dt) && control_dt > 0 && control_dt <= 1.0)) bad("control_dt", "must be in (0, 1] s");
  if (substeps < 1 || substeps > 1000) bad("substeps", "must be in [1, 1000]");
  if (solver_iterations < 1 || solver_iterations > 10000) bad("solver_iterations", "must be in [1, 10000]");
  if (!std::isfinite(gravity) || std::abs(gravity) > 1000) bad("gravity", "must be finite, |g| <= 1000 m/s^2");
  if (!(std::isfinite(contact_erp) && contact_erp >= 0 && contact_erp <= 1)) bad("contact_erp", "must be in [0, 1]");
  if (!(std::isfinite(ground_friction) && ground_friction >= 0)) bad("ground_friction", "must be >= 0");
  if (!(std::isfinite(ground_restitution) && ground_restitution >= 0 && ground_restitution <= 1))
    bad("ground_restitution", "must be in [0, 1]");
}

namespace {

// A link collider that decides self-collision from a table computed once at build time on
// the robot's original link tree (PyBullet's rule; see World::Impl::build), instead of
// Bullet's walk up the ancestor chain of the (possibly merged) Bullet tree. Bullet asks it in
// the broadphase filter below and again in the narrowphase (needsCollision).
class LinkCollider : public btMultiBodyLinkCollider {
 public:
  LinkCollider(btMultiBody* mb, int bullet_link, int original_link, const std::vector<char>* allowed, int stride)
      : btMultiBodyLinkCollider(mb, bullet_link), original_link_(original_link), stride_(stride), allowed_(allowed) {}
  int original_link() const { return original_link_; }
  bool checkCollideWithOverride(const btCollisionObject* co) const override {
    const btMultiBodyLinkCollider* other = btMultiBodyLinkCollider::upcast(co);
    if (!other || other->m_multiBody != m_multiBody) return true;
    // Every collider of our multibody is a LinkCollider (World::Impl::build makes them all).
    const int o = static_cast<const LinkCollider*>(other)->original_link_;
    return (*allowed_)[static_cast<std::size_t>(original_link_ * stride_ + o)] != 0;
  }

 private:
  int original_link_;
  int stride_;
  const std::vector<char>* allowed_;  // (links x links), owned by World::Impl
};

// PyBullet's filter mode B3_FILTER_GROUPAMASKB_OR_GROUPBMASKA, plus the multibody's own
// self-collision rule applied already in the broadphase (so excluded pairs cost nothing).
struct OverlapFilter : public btOverlapFilterCallback {
  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    const bool groups = (p0->m_collisionFilterGroup & p1->m_collisionFilterMask) != 0 ||
                        (p1->m_collisionFilterGroup & p0->m_collisionFilterMask) != 0;
    if (!groups) return false;
    const auto* c0 = static_cast<const btCollisionObject*>(p0->m_clientObject);
    const auto* c1 = static_cast<const btCollisionObject*>(p1->m_clientObject);
    return c0->checkCollideWithOverride(c1) && c1->checkCollideWithOverride(c0);
  }
};

btVector3 bv(const std::array<double, 3>& a) { return btVector3(a[0], a[1], a[2]); }
btQuaternion bq(const std::array<double, 4>& q) { return btQuaternion(q[0], q[1], q[2], q[3]); }

constexpr double kBlowUp = 1e8;  // any state magnitude beyond this is treated as a blow-up
constexpr double kNoLimit = 1000;  // a joint range reaching +-1000 (m or rad) is no limit

// Joint limit as in the bullet3 snapshot PyBullet's reference runs came from: both rows (lower and
// upper) are created every substep, also while the joint is inside its range; a row that is not
// yet violated gets the velocity target -distance/dt, so the joint may reach but not cross the
// limit within the substep (speculative limit). Debian's Bullet 3.24 skips rows that are not
// violated, which lets fast joints overshoot by a whole substep and then (beyond the
// split-impulse threshold) never be pushed back. Otherwise identical to
// btMultiBodyJointLimitConstraint (ERP m_erp within the threshold, velocity-only beyond it).
class SpeculativeJointLimit : public btMultiBodyJointLimitConstraint {
 public:
  using btMultiBodyJointLimitConstraint::btMultiBodyJointLimitConstraint;

  // Shapeless links have no collider (see World::Impl::build), and Bullet drops a constraint
  // whose island id is -1. A multibody's colliders always form one island, so the island of
  // the nearest ancestor (else any link) that has a collider is this joint's island.
  int getIslandIdA() const override { return island_of(m_bodyA, m_linkA); }
  int getIslandIdB() const override { return island_of(m_bodyB, m_linkB); }

  static int island_of(const btMultiBody* mb, int link) {
    for (int l = link; l >= 0; l = mb->getParent(l))
      if (mb->getLink(l).m_collider) return mb->getLink(l).m_collider->getIslandTag();
    if (mb->getBaseCollider()) return mb->getBaseCollider()->getIslandTag();
    for (int l = 0; l < mb->getNumLinks(); ++l)
      if (mb->getLink(l).m_collider) return mb->getLink(l).m_collider->getIslandTag();
    return -1;
  }

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
    setPosition(0, m_bodyA->getJointPos(m_linkA) - m_lowerBound);
    setPosition(1, m_upperBound - m_bodyA->getJointPos(m_linkA));
    // Cost: the base class fills each row against body A *and* body B, which are the same
    // multibody, with one of the two Jacobians zero, so it runs four O(links) unit-impulse
    // responses (calcAccelerationDeltasMultiDof) per joint and substep; this was 40-60 % of
    // all step time. Here each row is filled against body A only (B = the solver's fixed
    // body, which contributes exactly 0), and the upper row's response is the lower row's
    // negated (the response is linear and IEEE negation is exact): one response per joint.
    // Every number the solver uses is bit-identical; only the signs of zero terms can differ.
    btMultiBody* const body_b = m_bodyB;
    m_bodyB = nullptr;
    const int first = rows.size();
    btMultiBodySolverConstraint& lower = rows.expandNonInitializing();
    lower.m_solverBodyIdA = -1;
    lower.m_solverBodyIdB = data.m_fixedBodyId;
    lower.m_orgConstraint = this;
    lower.m_orgDofIndex = 0;
    const btVector3 zero(0, 0, 0);
    const btScalar rel_vel_lower = fillMultiBodyConstraint(lower, data, jacobianA(0), nullptr, zero, zero, zero, zero,
                                                           0, info, 0, m_maxAppliedImpulse);
    m_bodyB = body_b;
    const int ndof = m_bodyA->getNumDofs() + 6;
    {
      btMultiBodySolverConstraint& upper = rows.expandNonInitializing();
      upper = rows[first];
      upper.m_orgDofIndex = 1;
      upper.m_jacAindex = data.m_jacobians.size();
      data.m_jacobians.resize(upper.m_jacAindex + ndof);
      data.m_deltaVelocitiesUnitImpulse.resize(upper.m_jacAindex + ndof);
      const int from = rows[first].m_jacAindex;
      for (int i = 0; i < ndof; ++i) {
        data.m_jacobians[upper.m_jacAindex + i] = -data.m_jacobians[from + i];
        data.m_deltaVelocitiesUnitImpulse[upper.m_jacAindex + i] = -data.m_deltaVelocitiesUnitImpulse[from + i];
      }
    }
    for (int row = 0; row < 2; ++row) {
      btMultiBodySolverConstraint& c = rows[first + row];
      // Row-to-link force write-back is unused (no joint feedback); zero as the A+B pair summed to.
      c.m_contactNormal1.setZero();
      c.m_contactNormal2.setZero();
      c.m_relpos1CrossNormal.setZero();
      c.m_relpos2CrossNormal.setZero();
      c.m_angularComponentA.setZero();
      c.m_angularComponentB.setZero();
      const btScalar penetration = getPosition(row);
      const btScalar rel_vel = row ? -rel_vel_lower : rel_vel_lower;
      btScalar positional_error = 0;
      btScalar velocity_error = -rel_vel;
      const bool split = info.m_splitImpulse && penetration <= info.m_splitImpulsePenetrationThreshold;
      const btScalar erp = split ? info.m_erp2 : info.m_erp;
      if (penetration > 0) {
        velocity_error = -penetration / info.m_timeStep;
      } else {
        positional_error = -penetration * erp / info.m_timeStep;
      }
      const btScalar penetration_impulse = positional_error * c.m_jacDiagABInv;
      const btScalar velocity_impulse = velocity_error * c.m_jacDiagABInv;
      if (!split) {
        c.m_rhs = penetration_impulse + velocity_impulse;
        c.m_rhsPenetration = 0;
      } else {
        c.m_rhs = velocity_impulse;
        c.m_rhsPenetration = penetration_impulse;
      }
    }
  }
};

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

struct World::Impl {
  std::shared_ptr<const RobotModel> robot;
  PhysicsOptions options;
  const RobotModel::Impl* model = nullptr;

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  OverlapFilter filter;
  btHashedOverlappingPairCache pair_cache;
  btDbvtBroadphase broadphase{&pair_cache};
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  btStaticPlaneShape ground_plane{btVector3(0, 0, 1), 0};
  btCompoundShape ground_compound;
  btCollisionObject ground;

  std::unique_ptr<btMultiBody> mb;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCompoundShape>> compounds;
  std::vector<std::unique_ptr<LinkCollider>> colliders;
  std::vector<std::unique_ptr<SpeculativeJointLimit>> limits;

  // Original links (links() order, index 0 = base) -> Bullet bodies (0 = base, k + 1 = Bullet
  // link k). With merge_fixed_links several original links can share one Bullet body.
  std::vector<int> body_of;
  std::vector<btTransform> body_to_com;  // Bullet body COM frame -> the original link's COM frame
  std::vector<char> com_is_body;         // body_to_com is the identity (no arithmetic needed)
  std::vector<char> allowed_pairs;       // self-collision table on original links, (n+1) x (n+1)

  // per-step caches (preallocated)
  std::vector<btQuaternion> body_world_to_local;  // per Bullet body
  std::vector<btVector3> body_com_world;
  std::vector<btQuaternion> world_to_local;  // per original link
  std::vector<btVector3> com_world;
  std::vector<btVector3> omega_local, vel_local;  // per Bullet body
  std::vector<char> ground_contact;               // per original link
  std::vector<int> motor_link;  // Bullet link index of each motor
  Eigen::VectorXd last_torque;
  bool ok = true;

  void build();
  void refresh();
  void check_finite();
  void clear_contacts();
  // World COM velocity and angular velocity of original link `link` (world frame).
  void link_velocity(int link, btVector3& v, btVector3& w);
};

void World::Impl::build() {
  model = &robot->impl();
  gDbvtMargin = btScalar(0);  // PyBullet sets this process-wide too
  pair_cache.setOverlapFilterCallback(&filter);
  broadphase.setVelocityPrediction(0);
  world = std::make_unique<btMultiBodyDynamicsWorld>(&dispatcher, &broadphase, &solver, &collision_config);
  world->setForceUpdateAllAabbs(false);
  world->setGravity(btVector3(0, 0, options.gravity));
  auto& si = world->getSolverInfo();
  si.m_numIterations = options.solver_iterations;
  si.m_erp2 = options.contact_erp;
  si.m_erp = 0.2;
  si.m_frictionERP = 0.2;
  si.m_linearSlop = 0.00001;
  si.m_minimumSolverBatchSize = 0;
  si.m_warmstartingFactor = 0.1;
  si.m_leastSquaresResidualThreshold = 1e-7;
  si.m_globalCfm = 0;
  si.m_splitImpulse = 1;
  world->getDispatchInfo().m_deterministicOverlappingPairs = true;

  // Ground first (PyBullet loads the stadium before the robot: it gets the lowest proxy id).
  ground_compound.addChildShape(btTransform::getIdentity(), &ground_plane);
  ground.setCollisionShape(&ground_compound);
  ground.setWorldTransform(btTransform::getIdentity());
  ground.setCollisionFlags(ground.getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  ground.setFriction(options.ground_friction);
  ground.setRestitution(options.ground_restitution);
  ground.setRollingFriction(0);
  ground.setSpinningFriction(0);
  world->addCollisionObject(&ground, int(btBroadphaseProxy::StaticFilter),
                            int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter));

  const auto& links = model->links;
  const auto& joints = model->joints;
  const auto& desc = model->link_desc;
  const int n = static_cast<int>(links.size()) - 1;
  auto inertial_frame = [&](int l) { return btTransform(bq(desc[l].inertial_quat), bv(desc[l].inertial_xyz)); };
  auto joint_origin = [&](int l) { return btTransform(bq(desc[l].joint_quat), bv(desc[l].joint_xyz)); };

  // Bodies. Each original link either starts a Bullet body of its own or, across a fixed
  // joint, joins its parent's body. A fixed joint is a rigid attachment in Featherstone, so a
  // merged body moves exactly as the two links did, with two exceptions that the merge rule
  // avoids: btMultiBody damps every link separately (force -m v (k + k|v|) at the link's COM,
  // torque -I w (k + k|w|)), which is not additive over links, so a body keeps at most one
  // link with mass; and contact manifolds (at most 4 points) are per collider pair, so a body
  // keeps at most one link with shapes (one collider, its Bullet m_collider, as before). The
  // children of a fixed base are not merged into it. With one massive link per body, the
  // body's COM frame is that link's inertial frame and its mass and inertia are that link's
  // own: nothing is summed, only the frames are composed once at build time instead of
  // through the fixed joints every substep (rounding differences only). The MJCF ports'
  // massless joint links merge with the massive link below them this way.
  struct Body {
    int root = 0;        // original link whose joint is this body's joint
    int frame = 0;       // original link whose inertial frame is the body's COM frame
    bool massive = false, shaped = false;
  };
  std::vector<Body> bodies;
  body_of.assign(n + 1, 0);
  std::vector<btTransform> root_to_link(n + 1, btTransform::getIdentity());  // body root link frame -> link frame
  bodies.push_back({0, 0, links[0].mass > 0, !desc[0].shapes.empty()});
  for (int l = 1; l <= n; ++l) {
    const int p = links[l].parent;
    Body& pb = bodies[static_cast<std::size_t>(body_of[p])];
    const bool massive = links[l].mass > 0;  // a massless link has zero inertia (validated)
    const bool shaped = !desc[l].shapes.empty();
    const bool merge = options.merge_fixed_links && joints[l - 1].type == JointType::kFixed &&
                       !(body_of[p] == 0 && model->fixed_base) && !(massive && pb.massive) && !(shaped && pb.shaped);
    if (merge) {
      body_of[l] = body_of[p];
      root_to_link[l] = root_to_link[p] * joint_origin(l);
      if (massive) pb.frame = l;
      pb.massive = pb.massive || massive;
      pb.shaped = pb.shaped || shaped;
    } else {
      body_of[l] = static_cast<int>(bodies.size());
      bodies.push_back({l, l, massive, shaped});
    }
  }
  const int nb = static_cast<int>(bodies.size()) - 1;  // Bullet links
  // link_to_body[l]: original link frame -> its body's COM frame. For the body's frame link
  // this is its own inverse inertial frame, computed exactly as without merging.
  std::vector<btTransform> link_to_body(n + 1);
  body_to_com.assign(n + 1, btTransform::getIdentity());
  com_is_body.assign(n + 1, 1);
  for (int l = 0; l <= n; ++l) {
    const Body& b = bodies[static_cast<std::size_t>(body_of[l])];
    if (l == b.frame) {
      link_to_body[l] = inertial_frame(l).inverse();
    } else {
      const btTransform root_to_com = root_to_link[b.frame] * inertial_frame(b.frame);
      link_to_body[l] = root_to_com.inverse() * root_to_link[l];
      body_to_com[l] = link_to_body[l] * inertial_frame(l);
      com_is_body[l] = 0;
    }
  }

  const Body& base = bodies[0];
  mb = std::make_unique<btMultiBody>(nb, links[base.frame].mass, bv(links[base.frame].inertia_diagonal), model->fixed_base,
                                     false);
  mb->setHasSelfCollision(model->self_collision);
  for (int k = 1; k <= nb; ++k) {
    const Body& b = bodies[static_cast<std::size_t>(k)];
    const int l = b.root;
    const auto& j = joints[l - 1];
    const int parent = links[l].parent;
    const int parent_body = body_of[parent];
    const btTransform offset_a = link_to_body[parent] * joint_origin(l);
    const btTransform offset_b = link_to_body[l];
    const btQuaternion parent_rot_to_this = offset_b.getRotation() * offset_a.inverse().getRotation();
    const btVector3 axis = quatRotate(offset_b.getRotation(), bv(j.axis));  // not normalised
    const double mass = links[b.frame].mass;
    const btVector3 inertia = bv(links[b.frame].inertia_diagonal);
    switch (j.type) {
      case JointType::kFixed:
        mb->setupFixed(k - 1, mass, inertia, parent_body - 1, parent_rot_to_this, offset_a.getOrigin(),
                       -offset_b.getOrigin(), true);
        break;
      case JointType::kRevolute:
      case JointType::kContinuous:
        mb->setupRevolute(k - 1, mass, inertia, parent_body - 1, parent_rot_to_this, axis, offset_a.getOrigin(),
                          -offset_b.getOrigin(), true);
        break;
      case JointType::kPrismatic:
        mb->setupPrismatic(k - 1, mass, inertia, parent_body - 1, parent_rot_to_this, axis, offset_a.getOrigin(),
                           -offset_b.getOrigin(), true);
        break;
    }
    auto& link = mb->getLink(k - 1);
    link.m_jointDamping = 0;
    link.m_jointFriction = 0;
    if (j.limited) {
      link.m_jointLowerLimit = j.lower;
      link.m_jointUpperLimit = j.upper;
    }
    if (model->exclude_all_parents) link.m_flags |= BT_MULTIBODYLINKFLAGS_DISABLE_ALL_PARENT_COLLISION;
  }
  mb->finalizeMultiDof();
  mb->setBaseWorldTransform(btTransform(bq(model->base_orientation), bv(model->base_position)));
  world->addMultiBody(mb.get());

  // Self-collision table on the original links, Bullet's btMultiBodyLinkCollider rule as
  // PyBullet applies it to the URDF's tree: no pairs without self-collision; with
  // exclude_all_parents (URDF_USE_SELF_COLLISION_EXCLUDE_ALL_PARENTS) no pair where one link is
  // an ancestor of the other; otherwise every pair. Links merged into one body never form a
  // pair (a body has one collider), and all those pairs are ancestor pairs or involve a
  // shapeless link. Looked up by LinkCollider in the broadphase filter and the narrowphase.
  allowed_pairs.assign(static_cast<std::size_t>((n + 1) * (n + 1)), 0);
  if (model->self_collision) {
    auto is_ancestor = [&](int a, int b) {  // a is a strict ancestor of b
      for (int l = links[b].parent; l >= 0; l = links[l].parent)
        if (l == a) return true;
      return false;
    };
    for (int a = 0; a <= n; ++a)
      for (int b = 0; b <= n; ++b)
        allowed_pairs[static_cast<std::size_t>(a * (n + 1) + b)] =
            a != b && !(model->exclude_all_parents && (is_ancestor(a, b) || is_ancestor(b, a)));
  }

  // Colliders, in link order (PyBullet creates them during the same depth-first pass), one per
  // original link with shapes, attached to its Bullet body. Links without shapes (the massless
  // joint links of the MJCF port) get none: PyBullet gives them an empty collider, but in the
  // Dbvt broadphase (margin 0) an empty compound's inverted AABB is re-inserted into the tree
  // every substep, a fifth of the collision cost for Ant and Humanoid. Their joint limits find
  // their island through SpeculativeJointLimit::island_of. A robot without any shape keeps one
  // empty collider per Bullet body (else no island would exist at all).
  bool any_shape = false;
  for (int l = 0; l <= n; ++l) any_shape = any_shape || !desc[l].shapes.empty();
  for (int l = 0; l <= n; ++l) {
    const int body = body_of[l];
    if (any_shape ? desc[l].shapes.empty() : (l == 0 || bodies[static_cast<std::size_t>(body)].root != l)) continue;
    const btTransform& inv_inertial = link_to_body[l];
    auto compound = std::make_unique<btCompoundShape>();
    for (const auto& s : desc[l].shapes) {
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
      }
      compound->addChildShape(child, shape.get());
      shapes.push_back(std::move(shape));
    }
    auto col = std::make_unique<LinkCollider>(mb.get(), body - 1, l, &allowed_pairs, n + 1);
    col->setCollisionShape(compound.get());
    col->setFriction(desc[l].friction);
    col->setRestitution(0);
    col->setRollingFriction(0);
    col->setSpinningFriction(0);
    const bool is_static = l == 0 && model->fixed_base;
    const bool shapeless = desc[l].shapes.empty();  // only in a robot without any shape
    const int group = shapeless  ? 0
                      : is_static ? int(btBroadphaseProxy::StaticFilter)
                                  : int(btBroadphaseProxy::DefaultFilter);
    const int mask = shapeless  ? 0
                     : is_static ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                 : int(btBroadphaseProxy::AllFilter);
    if (body == 0)
      mb->setBaseCollider(col.get());
    else
      mb->getLink(body - 1).m_collider = col.get();
    world->addCollisionObject(col.get(), group, mask);
    compounds.push_back(std::move(compound));
    colliders.push_back(std::move(col));
  }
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
    auto c = std::make_unique<SpeculativeJointLimit>(mb.get(), body_of[l] - 1, j.lower, j.upper);
    c->setMaxAppliedImpulse(100);
    world->addMultiBodyConstraint(c.get());
    limits.push_back(std::move(c));
  }
  body_world_to_local.resize(nb + 1);
  body_com_world.resize(nb + 1);
  world_to_local.resize(n + 1);
  com_world.resize(n + 1);
  omega_local.resize(nb + 1);
  vel_local.resize(nb + 1);
  ground_contact.assign(n + 1, 0);
  for (const auto& m : model->motors) motor_link.push_back(body_of[joints[m.joint_index].child_link] - 1);
  last_torque = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model->motors.size()));
}

void World::Impl::refresh() {
  const int nb = mb->getNumLinks();
  body_world_to_local[0] = mb->getWorldToBaseRot();
  body_com_world[0] = mb->getBasePos();
  for (int k = 0; k < nb; ++k) {
    const int p = mb->getParent(k);
    body_world_to_local[k + 1] = mb->getParentToLocalRot(k) * body_world_to_local[p + 1];
    body_com_world[k + 1] = body_com_world[p + 1] + quatRotate(body_world_to_local[k + 1].inverse(), mb->getRVector(k));
  }
  for (std::size_t l = 0; l < com_world.size(); ++l) {
    const auto b = static_cast<std::size_t>(body_of[l]);
    if (com_is_body[l]) {
      world_to_local[l] = body_world_to_local[b];
      com_world[l] = body_com_world[b];
    } else {
      world_to_local[l] = body_to_com[l].getRotation().inverse() * body_world_to_local[b];
      com_world[l] = body_com_world[b] + quatRotate(body_world_to_local[b].inverse(), body_to_com[l].getOrigin());
    }
  }
  std::fill(ground_contact.begin(), ground_contact.end(), 0);
  const int nm = dispatcher.getNumManifolds();
  for (int i = 0; i < nm; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    if (m->getNumContacts() <= 0) continue;
    const btCollisionObject* other = nullptr;
    if (m->getBody0() == &ground)
      other = m->getBody1();
    else if (m->getBody1() == &ground)
      other = m->getBody0();
    if (!other) continue;
    const auto* col = btMultiBodyLinkCollider::upcast(other);
    if (col && col->m_multiBody == mb.get()) ground_contact[static_cast<const LinkCollider*>(col)->original_link()] = 1;
  }
  check_finite();
}

void World::Impl::link_velocity(int link, btVector3& v, btVector3& w) {
  const auto b = static_cast<std::size_t>(body_of[static_cast<std::size_t>(link)]);
  if (b == 0) {
    v = mb->getBaseVel();
    w = mb->getBaseOmega();
  } else {
    mb->compTreeLinkVelocities(omega_local.data(), vel_local.data());
    const btQuaternion to_world = body_world_to_local[b].inverse();
    v = quatRotate(to_world, vel_local[b]);
    w = quatRotate(to_world, omega_local[b]);
  }
  if (!com_is_body[static_cast<std::size_t>(link)])  // the link's COM is offset from its body's
    v += w.cross(quatRotate(body_world_to_local[b].inverse(), body_to_com[static_cast<std::size_t>(link)].getOrigin()));
}

void World::Impl::check_finite() {
  auto fin = [](double v) { return std::isfinite(v) && std::abs(v) < kBlowUp; };
  auto fin3 = [&](const btVector3& v) { return fin(v.x()) && fin(v.y()) && fin(v.z()); };
  bool good = fin3(mb->getBasePos()) && fin3(mb->getBaseVel()) && fin3(mb->getBaseOmega());
  const btQuaternion& q = mb->getWorldToBaseRot();
  good = good && fin(q.x()) && fin(q.y()) && fin(q.z()) && fin(q.w());
  for (int k = 0; good && k < mb->getNumLinks(); ++k) {
    if (mb->getLink(k).m_dofCount == 0) continue;
    good = fin(mb->getJointPos(k)) && fin(mb->getJointVel(k));
  }
  for (std::size_t k = 0; good && k < com_world.size(); ++k) good = fin3(com_world[k]);
  if (!good) ok = false;
}

void World::Impl::clear_contacts() {
  auto* cache = broadphase.getOverlappingPairCache();
  for (auto& c : colliders)
    if (c->getBroadphaseHandle()) cache->cleanProxyFromPairs(c->getBroadphaseHandle(), &dispatcher);
}

// --------------------------------------------------------------------------------------------
World::World(std::shared_ptr<const RobotModel> robot, const PhysicsOptions& options) : impl_(std::make_unique<Impl>()) {
  if (!robot) throw std::invalid_argument("World: robot is null");
  options.validate();
  impl_->robot = std::move(robot);
  impl_->options = options;
  impl_->build();
  Rng unused(0);
  reset(ResetMode::kZero, unused);
}

World::~World() {
  if (!impl_) return;
  auto& I = *impl_;
  for (auto& c : I.limits) I.world->removeMultiBodyConstraint(c.get());
  for (auto& c : I.colliders) I.world->removeCollisionObject(c.get());
  if (I.mb) I.world->removeMultiBody(I.mb.get());
  I.world->removeCollisionObject(&I.ground);
  I.limits.clear();
  I.colliders.clear();
  I.mb.reset();
  I.world.reset();
}

World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const RobotModel& World::robot() const { return *impl_->robot; }
const PhysicsOptions& World::options() const { return impl_->options; }

void World::reset(ResetMode mode, Rng& rng) {
  auto& I = *impl_;
  auto& mb = *I.mb;
  I.clear_contacts();
  mb.clearForcesAndTorques();
  mb.setBaseWorldTransform(btTransform(bq(I.model->base_orientation), bv(I.model->base_position)));
  mb.setBaseVel(btVector3(0, 0, 0));
  mb.setBaseOmega(btVector3(0, 0, 0));
  for (int k = 0; k < mb.getNumLinks(); ++k) {
    if (mb.getLink(k).m_dofCount == 0) continue;
    mb.setJointPos(k, 0);
    mb.setJointVel(k, 0);
  }
  if (mode == ResetMode::kNoisy) {
    const double w = I.model->reset_noise;
    for (int link : I.motor_link) mb.setJointPos(link, rng.uniform(-w, w));
  }
  btAlignedObjectArray<btQuaternion> q;
  btAlignedObjectArray<btVector3> m;
  mb.forwardKinematics(q, m);
  mb.updateCollisionObjectWorldTransforms(q, m);
  I.last_torque.setZero();
  I.ok = true;
  I.refresh();
  std::fill(I.ground_contact.begin(), I.ground_contact.end(), 0);
}

void World::step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  auto& I = *impl_;
  const auto nm = static_cast<Eigen::Index>(I.motor_link.size());
  if (action.size() != nm)
    throw std::invalid_argument("World::step: action has " + std::to_string(action.size()) + " entries, robot '" +
                                I.model->name + "' has " + std::to_string(nm) + " motors");
  if (!I.ok) return;
  for (Eigen::Index i = 0; i < nm; ++i) {
    if (!std::isfinite(action[i])) {
      I.ok = false;
      return;
    }
  }
  for (Eigen::Index i = 0; i < nm; ++i) {
    const double tau = I.model->motors[static_cast<std::size_t>(i)].max_torque * std::clamp(action[i], -1.0, 1.0);
    I.last_torque[i] = tau;
    I.mb->addJointTorque(I.motor_link[static_cast<std::size_t>(i)], tau);
  }
  const double h = I.options.control_dt / I.options.substeps;
  I.world->stepSimulation(I.options.control_dt, I.options.substeps, h);
  I.refresh();
}

bool World::numerically_ok() const { return impl_->ok; }

void World::motor_positions(Eigen::Ref<Eigen::VectorXd> q) const {
  const auto& I = *impl_;
  for (std::size_t i = 0; i < I.motor_link.size(); ++i) q[static_cast<Eigen::Index>(i)] = I.mb->getJointPos(I.motor_link[i]);
}
void World::motor_velocities(Eigen::Ref<Eigen::VectorXd> qd) const {
  const auto& I = *impl_;
  for (std::size_t i = 0; i < I.motor_link.size(); ++i) qd[static_cast<Eigen::Index>(i)] = I.mb->getJointVel(I.motor_link[i]);
}
void World::applied_torques(Eigen::Ref<Eigen::VectorXd> tau) const { tau = impl_->last_torque; }

std::array<double, 3> World::torso_position() const {
  const auto& p = impl_->com_world[static_cast<std::size_t>(impl_->model->torso_index)];
  return {p.x(), p.y(), p.z()};
}
std::array<double, 4> World::torso_orientation() const {
  const btQuaternion q = impl_->world_to_local[static_cast<std::size_t>(impl_->model->torso_index)].inverse();
  return {q.x(), q.y(), q.z(), q.w()};
}
std::array<double, 3> World::torso_rpy() const {
  const auto q = torso_orientation();
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double sarg = -2 * (x * z - w * y);
  const double pi = 3.14159265358979323846;
  if (sarg <= -0.99999) return {0, -0.5 * pi, 2 * std::atan2(x, -y)};
  if (sarg >= 0.99999) return {0, 0.5 * pi, 2 * std::atan2(-x, y)};
  return {std::atan2(2 * (y * z + w * x), w * w - x * x - y * y + z * z), std::asin(sarg),
          std::atan2(2 * (x * y + w * z), w * w + x * x - y * y - z * z)};
}
std::array<double, 3> World::torso_linear_velocity() const {
  btVector3 v, w;
  impl_->link_velocity(impl_->model->torso_index, v, w);
  return {v.x(), v.y(), v.z()};
}
std::array<double, 3> World::torso_angular_velocity() const {
  btVector3 v, w;
  impl_->link_velocity(impl_->model->torso_index, v, w);
  return {w.x(), w.y(), w.z()};
}
void World::foot_contacts(Eigen::Ref<Eigen::VectorXd> contacts) const {
  const auto& I = *impl_;
  for (std::size_t i = 0; i < I.model->foot_link_indices.size(); ++i)
    contacts[static_cast<Eigen::Index>(i)] = I.ground_contact[static_cast<std::size_t>(I.model->foot_link_indices[i])];
}
bool World::link_touches_ground(int link_index) const {
  const auto& I = *impl_;
  if (link_index < 0 || link_index >= static_cast<int>(I.ground_contact.size()))
    throw std::out_of_range("World::link_touches_ground: link index " + std::to_string(link_index));
  return I.ground_contact[static_cast<std::size_t>(link_index)] != 0;
}
std::array<double, 2> World::parts_mean_xy() const {
  const auto& I = *impl_;
  const std::size_t first = I.model->fixed_base ? 1 : 0;
  double sx = 0, sy = 0;
  for (std::size_t k = first; k < I.com_world.size(); ++k) {
    sx += I.com_world[k].x();
    sy += I.com_world[k].y();
  }
  const double count = static_cast<double>(I.com_world.size() - first + 1);  // + the floor at (0, 0)
  return {sx / count, sy / count};
}
void World::link_positions(std::vector<std::array<double, 3>>& out) const {
  const auto& I = *impl_;
  out.resize(I.com_world.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = {I.com_world[k].x(), I.com_world[k].y(), I.com_world[k].z()};
}

}  // namespace selfmodel
