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

// Joint limit with the row semantics of Bullet's btMultiBodyJointLimitConstraint (3.24, and the
// snapshot PyBullet's reference runs came from): each substep a row (lower or upper) is created
// only while that limit is reached or violated (distance <= 0); ERP m_erp within the
// split-impulse threshold, velocity-only beyond it. Measured against the reference: with it 9
// of the 10 fidelity cases pass (docs/robots.md). An earlier version created
// both rows every substep with a speculative velocity target -distance/dt (the 2014 bullet3
// code); that was not PyBullet's behaviour and cost Hopper B, HalfCheetah A, Ant B and
// Humanoid B their match. Only the row filling is ours (faster, same numbers), plus the island
// lookup for shapeless links.
class LimitConstraint : public btMultiBodyJointLimitConstraint {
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
    const bool need[2] = {getPosition(0) <= 0, getPosition(1) <= 0};
    if (!need[0] && !need[1]) return;
    // Cost: the base class fills each row against body A *and* body B, which are the same
    // multibody, with one of the two Jacobians zero, so it runs two O(links) unit-impulse
    // responses (calcAccelerationDeltasMultiDof) per row. Here a row is filled against body A
    // only (B = the solver's fixed body, which contributes exactly 0) with the row's nonzero
    // Jacobian (+e_dof lower, -e_dof upper). Every number the solver uses is bit-identical to
    // the base class (replayed trajectories byte-identical on all ten fidelity runs); only the
    // signs of zero terms can differ.
    const int ndof = m_bodyA->getNumDofs() + 6;
    upper_jacobian_.resize(static_cast<std::size_t>(ndof));
    btScalar* lower_jacobian = jacobianA(0);
    for (int i = 0; i < ndof; ++i) upper_jacobian_[static_cast<std::size_t>(i)] = -lower_jacobian[i];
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
      const btScalar rel_vel = fillMultiBodyConstraint(c, data, row ? upper_jacobian_.data() : lower_jacobian, nullptr,
                                                       zero, zero, zero, zero, 0, info, 0, m_maxAppliedImpulse);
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

 private:
  std::vector<btScalar> upper_jacobian_;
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
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<LimitConstraint>> limits;

  // per-step caches (preallocated; links() order, index 0 = base)
  std::vector<btQuaternion> world_to_local;
  std::vector<btVector3> com_world;
  std::vector<btVector3> omega_local, vel_local;
  std::vector<char> ground_contact;
  std::vector<int> motor_link;  // Bullet link index of each motor
  Eigen::VectorXd last_torque;
  bool ok = true;

  void build();
  void refresh();
  void check_finite();
  void clear_contacts();
  int bt_link(int link_index) const { return link_index - 1; }
  btTransform link_com_world(int link) const {
    return btTransform(world_to_local[link].inverse(), com_world[link]);
  }
};

void World::Impl::build() {
  model = &robot->impl();
  // PyBullet sets this process-wide too. Worlds are built concurrently by BulletVecEnv's
  // workers: write it once (a thread-safe static), not on every build (ThreadSanitizer
  // reported the repeated writes as a data race).
  static const bool dbvt_margin_set = (gDbvtMargin = btScalar(0), true);
  (void)dbvt_margin_set;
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
  mb = std::make_unique<btMultiBody>(n, links[0].mass, bv(links[0].inertia_diagonal), model->fixed_base, false);
  mb->setHasSelfCollision(model->self_collision);
  for (int l = 1; l <= n; ++l) {
    const auto& j = joints[l - 1];
    const int parent = links[l].parent;
    const btTransform parent2joint(bq(desc[l].joint_quat), bv(desc[l].joint_xyz));
    const btTransform offset_a = inertial_frame(parent).inverse() * parent2joint;
    const btTransform offset_b = inertial_frame(l).inverse();
    const btQuaternion parent_rot_to_this = offset_b.getRotation() * offset_a.inverse().getRotation();
    const btVector3 axis = quatRotate(offset_b.getRotation(), bv(j.axis));  // not normalised
    const double mass = links[l].mass;
    const btVector3 inertia = bv(links[l].inertia_diagonal);
    switch (j.type) {
      case JointType::kFixed:
        mb->setupFixed(l - 1, mass, inertia, parent - 1, parent_rot_to_this, offset_a.getOrigin(), -offset_b.getOrigin(),
                       true);
        break;
      case JointType::kRevolute:
      case JointType::kContinuous:
        mb->setupRevolute(l - 1, mass, inertia, parent - 1, parent_rot_to_this, axis, offset_a.getOrigin(),
                          -offset_b.getOrigin(), true);
        break;
      case JointType::kPrismatic:
        mb->setupPrismatic(l - 1, mass, inertia, parent - 1, parent_rot_to_this, axis, offset_a.getOrigin(),
                           -offset_b.getOrigin(), true);
        break;
    }
    auto& link = mb->getLink(l - 1);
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

  // Colliders, in link order (PyBullet creates them during the same depth-first pass). Links
  // without shapes (the massless joint links of the MJCF port) get none: PyBullet gives them
  // an empty collider, but in the Dbvt broadphase (margin 0) an empty compound's inverted AABB
  // is re-inserted into the tree every substep, a fifth of the collision cost for Ant and
  // Humanoid. Their joint limits find their island through LimitConstraint::island_of.
  // A robot without any shape keeps empty colliders (else no island would exist at all).
  bool any_shape = false;
  for (int l = 0; l <= n; ++l) any_shape = any_shape || !desc[l].shapes.empty();
  for (int l = 0; l <= n; ++l) {
    if (desc[l].shapes.empty() && (l == 0 || any_shape)) continue;
    const btTransform inv_inertial = inertial_frame(l).inverse();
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
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb.get(), l - 1);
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
    if (l == 0)
      mb->setBaseCollider(col.get());
    else
      mb->getLink(l - 1).m_collider = col.get();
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
    auto c = std::make_unique<LimitConstraint>(mb.get(), l - 1, j.lower, j.upper);
    c->setMaxAppliedImpulse(100);
    world->addMultiBodyConstraint(c.get());
    limits.push_back(std::move(c));
  }
  world_to_local.resize(n + 1);
  com_world.resize(n + 1);
  omega_local.resize(n + 1);
  vel_local.resize(n + 1);
  ground_contact.assign(n + 1, 0);
  for (const auto& m : model->motors) motor_link.push_back(joints[m.joint_index].child_link - 1);
  last_torque = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model->motors.size()));
}

void World::Impl::refresh() {
  const int n = mb->getNumLinks();
  world_to_local[0] = mb->getWorldToBaseRot();
  com_world[0] = mb->getBasePos();
  for (int k = 0; k < n; ++k) {
    const int p = mb->getParent(k);
    world_to_local[k + 1] = mb->getParentToLocalRot(k) * world_to_local[p + 1];
    com_world[k + 1] = com_world[p + 1] + quatRotate(world_to_local[k + 1].inverse(), mb->getRVector(k));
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
    if (col && col->m_multiBody == mb.get()) ground_contact[col->m_link + 1] = 1;
  }
  check_finite();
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
  auto& I = *impl_;
  const int t = I.model->torso_index;
  btVector3 v;
  if (t == 0) {
    v = I.mb->getBaseVel();
  } else {
    I.mb->compTreeLinkVelocities(I.omega_local.data(), I.vel_local.data());
    v = quatRotate(I.world_to_local[static_cast<std::size_t>(t)].inverse(), I.vel_local[static_cast<std::size_t>(t)]);
  }
  return {v.x(), v.y(), v.z()};
}
std::array<double, 3> World::torso_angular_velocity() const {
  auto& I = *impl_;
  const int t = I.model->torso_index;
  btVector3 w;
  if (t == 0) {
    w = I.mb->getBaseOmega();
  } else {
    I.mb->compTreeLinkVelocities(I.omega_local.data(), I.vel_local.data());
    w = quatRotate(I.world_to_local[static_cast<std::size_t>(t)].inverse(), I.omega_local[static_cast<std::size_t>(t)]);
  }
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
