// One robot on a ground plane in a Bullet btMultiBodyDynamicsWorld, set up as PyBullet does
// (spec §2): see docs/robots.md for the conventions.
#include "selfmodel/sim/world.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <new>
#include <cmath>
#include <stdexcept>
#include <string>

#include "selfmodel/core/error.hpp"
#include "sim/bullet.hpp"
#include "sim/robot_model_impl.hpp"
#include "sim/shapes.hpp"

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

// A collider of an original link whose COM frame is not its Bullet body's COM frame (links
// merged into a body, see World::Impl::build). Bullet places a link's m_collider at the body's
// COM frame; these stay at their own link's COM frame, so their compound shapes, and with them
// the contact breaking threshold Bullet derives from the shape's extent about the collider
// origin, are exactly those of the unmerged link. RobotWorld moves them.
struct ExtraCollider {
  btCollisionObject* collider;
  int body;            // Bullet body (0 = base, k + 1 = link k)
  btTransform offset;  // body COM frame -> the link's COM frame
};

// Unites the islands of all the robot's colliders before Bullet stores the island ids
// (calculateSimulationIslands), as Bullet itself does for the link colliders of a multibody:
// the robot stays one island, so its contacts and limits are solved together as before.
class IslandManager : public btSimulationIslandManager {
 public:
  explicit IslandManager(const std::vector<btCollisionObject*>* colliders) : colliders_(colliders) {}
  void storeIslandActivationState(btCollisionWorld* world) override {
    for (std::size_t i = 1; i < colliders_->size(); ++i)
      getUnionFind().unite((*colliders_)[i]->getIslandTag(), (*colliders_)[0]->getIslandTag());
    btSimulationIslandManager::storeIslandActivationState(world);
  }

 private:
  const std::vector<btCollisionObject*>* colliders_;
};

// btMultiBodyDynamicsWorld plus the hooks merged bodies need: extra colliders are moved at
// exactly the points where Bullet moves the link colliders (after integrating the positions;
// interpolation transforms after predicting them), from the same body frames Bullet computed
// there, and `before_substep` runs at the start of every internal step, where the velocities
// the ABA will use are final.
class RobotWorld : public btMultiBodyDynamicsWorld {
 public:
  RobotWorld(btDispatcher* d, btBroadphaseInterface* b, btMultiBodyConstraintSolver* s, btCollisionConfiguration* c)
      : btMultiBodyDynamicsWorld(d, b, s, c) {
    m_islandManager->~btSimulationIslandManager();  // allocated so by btDiscreteDynamicsWorld
    btAlignedFree(m_islandManager);
    void* mem = btAlignedAlloc(sizeof(IslandManager), 16);
    m_islandManager = new (mem) IslandManager(&robot_colliders);
  }
  std::vector<ExtraCollider> extras;
  std::vector<btCollisionObject*> robot_colliders;
  std::function<void()> before_substep;

  // Body frames as btMultiBody::updateCollisionObjectWorldTransforms computes them.
  void place_extras(const btAlignedObjectArray<btQuaternion>& world_to_local,
                    const btAlignedObjectArray<btVector3>& origin, bool world_transform) {
    for (auto& e : extras) {
      const btQuaternion& q = world_to_local[e.body];
      const btTransform t = btTransform(btQuaternion(-q.x(), -q.y(), -q.z(), q.w()), origin[e.body]) * e.offset;
      if (world_transform) e.collider->setWorldTransform(t);
      e.collider->setInterpolationWorldTransform(t);
    }
  }

 protected:
  void internalSingleStepSimulation(btScalar dt) override {
    if (before_substep) before_substep();
    btMultiBodyDynamicsWorld::internalSingleStepSimulation(dt);
  }
  void predictUnconstraintMotion(btScalar dt) override {
    btMultiBodyDynamicsWorld::predictUnconstraintMotion(dt);  // fills the scratch frames
    if (!extras.empty()) place_extras(m_scratch_world_to_local, m_scratch_local_origin, false);
  }
  void integrateTransforms(btScalar dt) override {
    btMultiBodyDynamicsWorld::integrateTransforms(dt);  // fills the scratch frames
    if (!extras.empty()) place_extras(m_scratch_world_to_local, m_scratch_local_origin, true);
  }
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
  const btCollisionObject* anchor = nullptr;  // any robot collider (all share one island)

  int island_of(const btMultiBody* mb, int link) const {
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
    btScalar* lower_jacobian = jacobianA(0);
    if (need[1]) {  // the negated Jacobian only when the upper row exists
      const int ndof = m_bodyA->getNumDofs() + 6;
      upper_jacobian_.resize(static_cast<std::size_t>(ndof));
      for (int i = 0; i < ndof; ++i) upper_jacobian_[static_cast<std::size_t>(i)] = -lower_jacobian[i];
    }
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
  std::unique_ptr<RobotWorld> world;

  btStaticPlaneShape ground_plane{btVector3(0, 0, 1), 0};
  btCompoundShape ground_compound;
  btCollisionObject ground;

  std::unique_ptr<btMultiBody> mb;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCompoundShape>> compounds;
  std::vector<std::unique_ptr<LinkCollider>> colliders;
  std::vector<std::unique_ptr<LimitConstraint>> limits;

  // Original links (links() order, index 0 = base) -> Bullet bodies (0 = base, k + 1 = Bullet
  // link k). With merge_fixed_links several original links can share one Bullet body.
  std::vector<int> body_of;
  std::vector<btTransform> body_to_com;  // Bullet body COM frame -> the original link's COM frame
  std::vector<char> com_is_body;         // body_to_com is the identity (no arithmetic needed)
  std::vector<char> allowed_pairs;       // self-collision table on original links, (n+1) x (n+1)
  btTransform base_start;                // Bullet base COM pose at reset

  // Bodies with more than one massive link and the damping correction they need.
  struct DampedMember {
    double mass;
    btVector3 inertia;  // principal, in the link's inertial frame
    btMatrix3x3 rot;    // link inertial axes -> body axes
    btVector3 offset;   // link COM in the body COM frame
  };
  struct DampedBody {
    int body = 0;
    double mass = 0;
    btVector3 inertia{0, 0, 0};
    std::vector<DampedMember> members;
    btVector3 force{0, 0, 0}, torque{0, 0, 0};  // correction applied so far in this control step (world)
  };
  std::vector<DampedBody> damped;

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
  void correct_damping();
  void refresh();
  void check_finite();
  void clear_contacts();
  // World COM velocity and angular velocity of original link `link` (world frame).
  void link_velocity(int link, btVector3& v, btVector3& w);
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
  world = std::make_unique<RobotWorld>(&dispatcher, &broadphase, &solver, &collision_config);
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
  // joint, joins its parent's body: a fixed joint is a rigid attachment, so the merged body
  // moves as the links did (Featherstone's Coriolis and gyroscopic terms, gravity and contact
  // Jacobians of a rigid group are those of one body with the summed spatial inertia). Three
  // things are per link in Bullet and are kept so:
  //  - contacts: one collider per original link with shapes (a manifold is per collider pair
  //    and holds at most 4 points), at that link's own COM frame with its own compound (the
  //    contact breaking threshold depends on the shape's extent about the collider origin);
  //    the one whose frame is the body's COM frame is the body's link.m_collider, the others
  //    are ExtraColliders that RobotWorld moves (all in the robot's one island);
  //  - self-collision: decided on the original tree (allowed_pairs); a link does not join a
  //    body that holds a link it may collide with (then it stays a Bullet link of its own);
  //  - damping: btMultiBody damps every link at its own COM (force m v (k + k|v|), torque
  //    I w (k + k|w|)), which does not add up over links; for a body with more than one
  //    massive link, correct_damping() applies the difference before every substep.
  // With one massive link (the MJCF ports' massless joint links above a massive link) the
  // body's COM frame is that link's inertial frame and nothing is summed. The children of a
  // fixed base are not merged into it.
  //
  // Self-collision table on the original links: btMultiBodyLinkCollider's rule as it acted on
  // the unmerged tree (no pairs without self-collision; with exclude_all_parents, PyBullet's
  // URDF_USE_SELF_COLLISION_EXCLUDE_ALL_PARENTS, no ancestor pairs). LinkCollider looks it up.
  allowed_pairs.assign(static_cast<std::size_t>((n + 1) * (n + 1)), 0);
  if (model->self_collision) {
    auto is_ancestor = [&](int a, int b) {  // a is a strict ancestor of b
      for (int l = links[b].parent; l >= 0; l = links[l].parent)
        if (l == a) return true;
      return false;
    };
    // Every link is set up with disableParentCollision (BT_MULTIBODYLINKFLAGS_DISABLE_PARENT_COLLISION),
    // so without exclude_all_parents a link still never collides with its direct parent.
    auto excluded = [&](int a, int b) {
      return model->exclude_all_parents ? is_ancestor(a, b) || is_ancestor(b, a)
                                        : (b > 0 && links[b].parent == a) || (a > 0 && links[a].parent == b);
    };
    for (int a = 0; a <= n; ++a)
      for (int b = 0; b <= n; ++b) allowed_pairs[static_cast<std::size_t>(a * (n + 1) + b)] = a != b && !excluded(a, b);
  }
  auto allowed = [&](int a, int b) { return allowed_pairs[static_cast<std::size_t>(a * (n + 1) + b)] != 0; };
  struct Body {
    int root = 0;                        // original link whose joint is this body's joint
    std::vector<int> members, massive;   // original links (link order)
  };
  std::vector<Body> bodies;
  body_of.assign(n + 1, 0);
  std::vector<btTransform> root_to_link(n + 1, btTransform::getIdentity());  // body root link frame -> link frame
  bodies.push_back({0, {0}, {}});
  for (int l = 1; l <= n; ++l) {
    const int p = links[l].parent;
    const int pb = body_of[p];
    bool merge = options.merge_fixed_links && joints[l - 1].type == JointType::kFixed && !(pb == 0 && model->fixed_base);
    if (merge && !desc[l].shapes.empty())
      for (int m : bodies[static_cast<std::size_t>(pb)].members)
        if (!desc[m].shapes.empty() && allowed(m, l)) merge = false;
    if (merge) {
      body_of[l] = pb;
      root_to_link[l] = root_to_link[p] * joint_origin(l);
    } else {
      body_of[l] = static_cast<int>(bodies.size());
      bodies.push_back({l, {}, {}});
    }
    bodies[static_cast<std::size_t>(body_of[l])].members.push_back(l);
  }
  for (int l = 0; l <= n; ++l)
    if (links[l].mass > 0) bodies[static_cast<std::size_t>(body_of[l])].massive.push_back(l);  // massless => zero inertia
  const int nb = static_cast<int>(bodies.size()) - 1;  // Bullet links

  // Each body's COM frame (in its root link's frame), mass and principal inertia.
  // link_to_body[l]: original link frame -> its body's COM frame.
  std::vector<btTransform> link_to_body(n + 1);
  std::vector<double> body_mass(nb + 1, 0.0);
  std::vector<btVector3> body_inertia(nb + 1, btVector3(0, 0, 0));
  body_to_com.assign(n + 1, btTransform::getIdentity());
  com_is_body.assign(n + 1, 1);
  for (int k = 0; k <= nb; ++k) {
    const Body& b = bodies[static_cast<std::size_t>(k)];
    if (b.massive.size() <= 1) {
      // The one massive link (else the root) gives the frame, mass and inertia, exactly as
      // without merging; for it link_to_body is computed exactly as without merging too.
      const int f = b.massive.empty() ? b.root : b.massive[0];
      const btTransform root_to_com = root_to_link[f] * inertial_frame(f);
      for (int l : b.members) {
        if (l == f) {
          link_to_body[l] = inertial_frame(l).inverse();
        } else {
          link_to_body[l] = root_to_com.inverse() * root_to_link[l];
          body_to_com[l] = link_to_body[l] * inertial_frame(l);
          com_is_body[l] = 0;
        }
      }
      body_mass[k] = links[f].mass;
      body_inertia[k] = bv(links[f].inertia_diagonal);
      continue;
    }
    // Several massive links: combined COM; inertia about it by the parallel-axis theorem in
    // the first massive link's inertial axes, diagonalised (axes kept when it is diagonal to
    // rounding, as for the symmetric Ant torso with its four legs).
    double mass = 0;
    btVector3 com(0, 0, 0);
    for (int l : b.massive) {
      mass += links[l].mass;
      com += links[l].mass * (root_to_link[l] * inertial_frame(l)).getOrigin();
    }
    com /= mass;
    const btMatrix3x3 axes0 = (root_to_link[b.massive[0]] * inertial_frame(b.massive[0])).getBasis();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (int l : b.massive) {
      const btTransform frame = root_to_link[l] * inertial_frame(l);
      const btMatrix3x3 rot = axes0.transpose() * frame.getBasis();  // link inertial axes -> axes0
      const btVector3 d = axes0.transpose() * (frame.getOrigin() - com);
      const btVector3 in = bv(links[l].inertia_diagonal);
      Eigen::Matrix3d r, dd;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          r(i, j) = rot[i][j];
          dd(i, j) = d[i] * d[j];
        }
      inertia += r * Eigen::Vector3d(in.x(), in.y(), in.z()).asDiagonal() * r.transpose();
      inertia += links[l].mass * (d.length2() * Eigen::Matrix3d::Identity() - dd);
    }
    btMatrix3x3 axes = axes0;
    const double scale = inertia.diagonal().cwiseAbs().maxCoeff();
    const double off = std::max({std::abs(inertia(0, 1)), std::abs(inertia(0, 2)), std::abs(inertia(1, 2))});
    if (off <= 1e-12 * scale) {
      body_inertia[k] = btVector3(inertia(0, 0), inertia(1, 1), inertia(2, 2));
    } else {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
      Eigen::Matrix3d v = eig.eigenvectors();
      if (v.determinant() < 0) v.col(2) = -v.col(2);
      const btMatrix3x3 vb(v(0, 0), v(0, 1), v(0, 2), v(1, 0), v(1, 1), v(1, 2), v(2, 0), v(2, 1), v(2, 2));
      axes = axes0 * vb;
      body_inertia[k] = btVector3(eig.eigenvalues()(0), eig.eigenvalues()(1), eig.eigenvalues()(2));
    }
    body_mass[k] = mass;
    btQuaternion q;
    axes.getRotation(q);
    const btTransform root_to_com(q, com);
    for (int l : b.members) {
      link_to_body[l] = root_to_com.inverse() * root_to_link[l];
      body_to_com[l] = link_to_body[l] * inertial_frame(l);
      com_is_body[l] = 0;
    }
    DampedBody db;
    db.body = k;
    db.mass = mass;
    db.inertia = body_inertia[k];
    for (int l : b.massive)
      db.members.push_back({links[l].mass, bv(links[l].inertia_diagonal), body_to_com[l].getBasis(), body_to_com[l].getOrigin()});
    damped.push_back(db);
  }
  // The Bullet base's COM pose for the robot's nominal base pose (that of link 0's COM frame).
  base_start = btTransform(bq(model->base_orientation), bv(model->base_position));
  if (!com_is_body[0]) base_start = base_start * body_to_com[0].inverse();

  mb = std::make_unique<btMultiBody>(nb, body_mass[0], body_inertia[0], model->fixed_base, false);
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
    const double mass = body_mass[k];
    const btVector3 inertia = body_inertia[k];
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
  mb->setBaseWorldTransform(base_start);
  world->addMultiBody(mb.get());

  // Colliders, in link order (PyBullet creates them during the same depth-first pass), one per
  // original link with shapes, attached to its Bullet body. Links without shapes (the massless
  // joint links of the MJCF port) get none: PyBullet gives them an empty collider, but in the
  // Dbvt broadphase (margin 0) an empty compound's inverted AABB is re-inserted into the tree
  // every substep, a fifth of the collision cost for Ant and Humanoid. Their joint limits find
  // their island through LimitConstraint::island_of. A robot without any shape keeps one
  // empty collider per Bullet link, the base excepted as before (else no island would exist).
  bool any_shape = false;
  for (int l = 0; l <= n; ++l) any_shape = any_shape || !desc[l].shapes.empty();
  for (int l = 0; l <= n; ++l) {
    const int body = body_of[l];
    if (any_shape ? desc[l].shapes.empty() : (l == 0 || bodies[static_cast<std::size_t>(body)].root != l)) continue;
    auto compound = build_link_compound(desc[l], shapes);  // at the link's own COM frame
    auto col = std::make_unique<LinkCollider>(mb.get(), body - 1, l, &allowed_pairs, n + 1);
    // PyBullet's URDF2Bullet uses a compound's only child at the identity directly. Done here for
    // a single mesh only (the shipped robots keep their one-child compounds, as measured).
    const bool single_mesh = desc[l].shapes.size() == 1 && desc[l].shapes[0].kind == ShapeDesc::Kind::kMesh &&
                             compound->getChildTransform(0) == btTransform::getIdentity();
    col->setCollisionShape(single_mesh ? compound->getChildShape(0) : compound.get());
    col->setFriction(desc[l].friction);
    const ContactInfo& contact = desc[l].contact;  // the URDF's <contact>, as PyBullet's URDF2Bullet
    col->setRestitution(contact.restitution.value_or(0));
    col->setRollingFriction(contact.rolling_friction.value_or(0));
    col->setSpinningFriction(contact.spinning_friction.value_or(0));
    if (contact.stiffness && contact.damping) col->setContactStiffnessAndDamping(*contact.stiffness, *contact.damping);
    if (contact.friction_anchor) col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    const bool is_static = l == 0 && model->fixed_base;
    const bool shapeless = desc[l].shapes.empty();  // only in a robot without any shape
    const int group = shapeless  ? 0
                      : is_static ? int(btBroadphaseProxy::StaticFilter)
                                  : int(btBroadphaseProxy::DefaultFilter);
    const int mask = shapeless  ? 0
                     : is_static ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                 : int(btBroadphaseProxy::AllFilter);
    const bool taken = (body == 0 ? mb->getBaseCollider() : mb->getLink(body - 1).m_collider) != nullptr;
    if (taken || !(com_is_body[l] || shapeless))
      world->extras.push_back({col.get(), body, body_to_com[l]});
    else if (body == 0)
      mb->setBaseCollider(col.get());
    else
      mb->getLink(body - 1).m_collider = col.get();
    world->addCollisionObject(col.get(), group, mask);
    world->robot_colliders.push_back(col.get());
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
    auto c = std::make_unique<LimitConstraint>(mb.get(), body_of[l] - 1, j.lower, j.upper);
    c->setMaxAppliedImpulse(100);
    c->anchor = colliders.empty() ? nullptr : colliders.front().get();
    world->addMultiBodyConstraint(c.get());
    limits.push_back(std::move(c));
  }
  body_world_to_local.resize(nb + 1);
  body_com_world.resize(nb + 1);
  if (!damped.empty()) world->before_substep = [this] { correct_damping(); };
  world_to_local.resize(n + 1);
  com_world.resize(n + 1);
  omega_local.resize(nb + 1);
  vel_local.resize(nb + 1);
  ground_contact.assign(n + 1, 0);
  for (const auto& m : model->motors) motor_link.push_back(body_of[joints[m.joint_index].child_link] - 1);
  last_torque = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model->motors.size()));
}

// btMultiBody damps each link at its own COM: bias force m v (k + k|v|) and torque
// I w (k + k|w|) in the link frame (computeAccelerationsArticulatedBodyAlgorithmMultiDof, at
// the velocities of the start of the substep). For a body made of several massive links it
// damps the body instead; the difference (body's damping minus the links' damping moved to the
// body's COM) is applied here as an external force and torque on the body, so that the ABA
// sees the links' damping. Called at the start of every substep (RobotWorld).
void World::Impl::correct_damping() {
  const double kl = mb->getLinearDamping(), ka = mb->getAngularDamping();
  bool tree = false;
  for (auto& d : damped) {
    btVector3 w, v;  // body frame
    if (d.body == 0) {
      w = quatRotate(mb->getWorldToBaseRot(), mb->getBaseOmega());
      v = quatRotate(mb->getWorldToBaseRot(), mb->getBaseVel());
    } else {
      if (!tree) mb->compTreeLinkVelocities(omega_local.data(), vel_local.data());
      tree = true;
      w = omega_local[static_cast<std::size_t>(d.body)];
      v = vel_local[static_cast<std::size_t>(d.body)];
    }
    btVector3 f = d.mass * v * (kl + kl * v.safeNorm());
    btVector3 t = d.inertia * w * (ka + ka * w.safeNorm());
    for (const auto& m : d.members) {
      const btVector3 wm = m.rot.transpose() * w;
      const btVector3 vm = m.rot.transpose() * (v + w.cross(m.offset));
      const btVector3 fm = m.rot * (m.mass * vm * (kl + kl * vm.safeNorm()));
      f -= fm;
      t -= m.rot * (m.inertia * wm * (ka + ka * wm.safeNorm())) + m.offset.cross(fm);
    }
    const btVector3 fw = mb->localDirToWorld(d.body - 1, f), tw = mb->localDirToWorld(d.body - 1, t);
    if (d.body == 0) {
      mb->addBaseForce(fw - d.force);
      mb->addBaseTorque(tw - d.torque);
    } else {
      mb->addLinkForce(d.body - 1, fw - d.force);
      mb->addLinkTorque(d.body - 1, tw - d.torque);
    }
    d.force = fw;
    d.torque = tw;
  }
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
  mb.setBaseWorldTransform(I.base_start);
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
  I.world->place_extras(q, m, true);
  for (auto& d : I.damped) d.force = d.torque = btVector3(0, 0, 0);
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
  for (auto& d : I.damped) d.force = d.torque = btVector3(0, 0, 0);  // stepSimulation cleared them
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
