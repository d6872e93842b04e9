#pragma once
// Private: World::Impl and the Bullet subclasses it is made of. world.cpp builds the Bullet
// world and keeps step, reset and the readers; the robot goes in by stages, each in its own file:
//   world_bodies.cpp     fixed-link merging, the merged bodies' inertia and damping, the btMultiBody
//   world_collision.cpp  self-collision table, collision shapes and colliders, their filtering
//   world_limits.cpp     joint limits and the order in which the solver sees them
//   world_hull_plane.cpp convex hulls against the ground: Bullet's algorithm with an exact early exit
//   world_ground_pair.cpp a link's compound against the ground's: Bullet's, minus tests that cannot fail
//   world_ground_nested.cpp a mesh's nested compound against the plane: the same
//   world_broadphase.cpp Bullet's broadphase, new pairs after a box update found by a scan
// All of them are compiled without FMA contraction (CMakeLists.txt), so that moving code between
// them changes no rounding.
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <memory>
#include <new>
#include <vector>

#include "selfmodel/sim/world.hpp"
#include "sim/actuator.hpp"
#include "sim/bullet.hpp"
#include "sim/robot_model_impl.hpp"
#include "sim/world_broadphase.hpp"
#include "sim/world_contact_rows.hpp"

namespace selfmodel {
namespace world_detail {

// A link collider that decides self-collision from a table computed once at build time on
// the robot's original link tree (PyBullet's rule; see World::Impl::build_collision_filter), instead of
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
    // Every collider of our multibody is a LinkCollider (World::Impl::build_colliders makes them all).
    const int o = static_cast<const LinkCollider*>(other)->original_link_;
    return (*allowed_)[static_cast<std::size_t>(original_link_ * stride_ + o)] != 0;
  }

 private:
  int original_link_;
  int stride_;
  const std::vector<char>* allowed_;  // (links x links), owned by World::Impl
};

// A collider of an original link whose COM frame is not its Bullet body's COM frame (links
// merged into a body, see World::Impl::build_collision_filter). Bullet places a link's m_collider at the body's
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

// Shared by the ground-contact algorithms below (world_hull_plane.cpp, world_ground_*.cpp).
// A margin far above rounding (distances here are O(1) m, rounding O(1e-15) m) and far below
// any distance that matters: a hull this close to the reach of a contact is handed to Bullet.
constexpr btScalar kReachSafety = 1e-7;
// Beyond this the fast paths' "every box test against the plane's +-1e30 box passes" argument
// is not made; such a pose is already far outside any simulation.
constexpr btScalar kFarOrigin = 1e15;

/// True when every entry of `t` is finite and its origin is within kFarOrigin of zero.
inline bool finite_and_near(const btTransform& t) {
  const btMatrix3x3& b = t.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(b[r][c])) return false;
  for (int i = 0; i < 3; ++i)
    if (!(std::fabs(t.getOrigin()[i]) < kFarOrigin)) return false;
  return true;
}

/// True when `shape`'s box is unbounded in every direction (+-1e25 or more), as Bullet makes a
/// btStaticPlaneShape's.
inline bool unbounded_box(const btCollisionShape* shape) {
  btVector3 lo, hi;
  shape->getAabb(btTransform::getIdentity(), lo, hi);
  return lo.x() <= -1e25 && lo.y() <= -1e25 && lo.z() <= -1e25 && hi.x() >= 1e25 && hi.y() >= 1e25 && hi.z() >= 1e25;
}

/// Bullet's refresh of the contact points a child algorithm keeps from the last substep: every
/// manifold of `child` with contacts is refreshed through `result`. `scratch` is emptied after.
void refresh_child_contacts(btCollisionAlgorithm& child, btManifoldArray& scratch, btManifoldResult* result);

/// Runs `child` on `child_wrap` (a child of the compound `compound_wrap`, index `k`) against
/// `other`, with `result` pointing at the child on the compound's side (whichever body that is)
/// and the child's index as that side's shape identifier, as Bullet's compound algorithms do.
void process_on_compound_side(btCollisionAlgorithm& child, const btCollisionObjectWrapper* compound_wrap,
                              const btCollisionObjectWrapper* child_wrap, int k, const btCollisionObjectWrapper* other,
                              const btDispatcherInfo& info, btManifoldResult* result);

// Bullet's convex-against-plane algorithm, with one exact shortcut: a shape that keeps no
// contact from earlier substeps and whose bounding box lies beyond the manifold's contact
// breaking threshold above the plane is skipped, where Bullet would run its support query (for
// a hull, a scan of every vertex) only to add no point. Every other case runs Bullet's own code,
// so contacts, manifolds and their order are Bullet's, bit for bit. Named for the mesh hulls it
// was written for; it serves every shape type in kConvexPlaneShapes (the compound passes below
// then also skip far capsules, spheres and boxes before forming their transforms). Mesh robots
// spend much of their collision time there: every hull of every link is tested against the
// ground every substep, since the plane's box is infinite and the broadphase culls nothing.
class HullPlaneAlgorithm : public btConvexPlaneCollisionAlgorithm {
 public:
  HullPlaneAlgorithm(btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                     const btCollisionObjectWrapper* body1, bool swapped, int perturbation_iterations,
                     int perturbation_threshold);
  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override;

 private:
  bool out_of_reach(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                    btScalar closest_distance) const;

 public:
  /// True while the manifold holds contact points from earlier substeps (then Bullet's code runs).
  bool keeps_contacts() const { return !manifold_ || manifold_->getNumContacts() > 0; }
  /// refresh_child_contacts for this algorithm as a child: nothing to do while its one manifold
  /// is empty (the usual case), which skips collecting the manifold list.
  void refresh_as_child(btManifoldArray& scratch, btManifoldResult* result) {
    if (keeps_contacts()) refresh_child_contacts(*this, scratch, result);
  }
  /// The distance (m) below which Bullet adds a contact: the manifold's breaking threshold.
  btScalar contact_reach() const { return manifold_->getContactBreakingThreshold(); }

 private:
  bool swapped_;
  btPersistentManifold* manifold_ = nullptr;  // the base's own manifold, or null
  btVector3 center_;                            // bounding sphere of the hull's box, hull frame
  btScalar radius_ = 0;
};

struct HullPlaneCreateFunc : public btCollisionAlgorithmCreateFunc {
  int perturbation_iterations = 1;
  int perturbation_threshold = 0;
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;
};

// The convex shape types HullPlaneAlgorithm stands in for against a static plane.
inline constexpr int kConvexPlaneShapes[] = {BOX_SHAPE_PROXYTYPE,        CONVEX_HULL_SHAPE_PROXYTYPE,
                                             SPHERE_SHAPE_PROXYTYPE,     MULTI_SPHERE_SHAPE_PROXYTYPE,
                                             CAPSULE_SHAPE_PROXYTYPE,    CYLINDER_SHAPE_PROXYTYPE};

// Registers the two create functions (shape-plane, plane-shape) with `dispatcher` in place of
// `config`'s for every type in kConvexPlaneShapes that `config` gives Bullet's convex-plane
// algorithm, copying its perturbation settings; leaves Bullet's in place and returns false when
// perturbation is on. The create functions must outlive the dispatcher's use of them.
bool install_hull_plane_algorithm(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                                  HullPlaneCreateFunc& hull_plane, HullPlaneCreateFunc& plane_hull);

// What the three compound passes below share: discrete collision only (no time of impact), the
// manifold Bullet hands down to child algorithms, a reusable manifold list, and whether the
// plane's box is unbounded (the premise of their fast paths).
class GroundPassAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  /// Not used: the world steps with discrete collision detection only.
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return btScalar(1);
  }

 protected:
  GroundPassAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                      const btCollisionObjectWrapper* body1, const btCollisionShape* plane)
      : btActivatingCollisionAlgorithm(ci, body0, body1),
        shared_manifold_(ci.m_manifold),
        plane_box_unbounded_(unbounded_box(plane)) {}
  /// The plane child of the ground's compound, which is `body0` or `body1` (is_ground).
  static const btCollisionShape* ground_plane(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1);
  btPersistentManifold* shared_manifold_;
  btManifoldArray scratch_;
  bool plane_box_unbounded_;
};

// Bullet's btCompoundCompoundCollisionAlgorithm for one pair only, a link's compound against the
// ground's (one btStaticPlaneShape child), with the same child pairs, child algorithms,
// manifolds and order: the child-pair cache is Bullet's btHashedSimplePairCache, the leaves are
// visited in Bullet's stack order, the same refresh, box tests and removal apply. What it leaves
// out is only what cannot change anything while both poses are finite and nearer than 1e15 m:
// the plane's box is unbounded (+-1e30), so every node and child box test passes and no pair is
// removed; the leaf order is then computed once, and a hull child whose bounding sphere is out
// of contact reach and that keeps no contact is skipped before its transform is formed (as
// HullPlaneAlgorithm would skip it after). Otherwise (non-finite or absurd poses, a distance
// query) every test runs. Bullet's gCompoundCompoundChildShapePairCallback hook is not called
// (this project never sets it).
class GroundCompoundAlgorithm : public GroundPassAlgorithm {
 public:
  GroundCompoundAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                          const btCollisionObjectWrapper* body1);
  ~GroundCompoundAlgorithm() override;
  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  void getAllContactManifolds(btManifoldArray& manifolds) override;
  /// True for the ground's shape: a compound with a dynamic tree and one static-plane child.
  static bool is_ground(const btCollisionShape* shape);

 private:
  struct HullChild {
    HullPlaneAlgorithm* algo = nullptr;  // the child pair's algorithm when it is a hull-plane one
    btVector3 center{0, 0, 0};           // bounding sphere of the hull's box, link compound frame
    btScalar radius = 0;
  };
  // Leaf pairs (child of tree0, child of tree1) in Bullet's traversal order; with `xform` null
  // every node pair counts as overlapping, else Bullet's node test with it applies.
  static std::vector<std::pair<int, int>> traversal(const btDbvtNode* root0, const btDbvtNode* root1,
                                                    const btTransform* xform, btScalar distance);
  void process_leaf(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1, int i0, int i1,
                    const btDispatcherInfo& info, btManifoldResult* result, bool test_boxes);
  void remove_child_algorithms();

  btHashedSimplePairCache cache_;
  std::vector<std::pair<int, int>> leaf_order_;
  std::vector<HullChild> hulls_;  // per child of the link's compound
  int revision0_ = 0, revision1_ = 0;
  bool ground_is_0_ = false;
};

// Creates GroundCompoundAlgorithm for a link-ground pair and Bullet's own compound-compound
// algorithm (`fallback`) for every other pair of compounds.
struct GroundCompoundCreateFunc : public btCollisionAlgorithmCreateFunc {
  btCollisionAlgorithmCreateFunc* fallback = nullptr;
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;
};

// Bullet's btCompoundCollisionAlgorithm for the ground's compound against one convex hull (a
// link whose only collision shape is a hull), on the same terms as GroundCompoundAlgorithm: the
// same child algorithm, refresh and side of the result; with finite, near poses the tree and box
// tests (which cannot fail against the unbounded plane) are left out and a far hull that keeps
// no contact is skipped; otherwise every test runs.
class GroundConvexAlgorithm : public GroundPassAlgorithm {
 public:
  GroundConvexAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, bool swapped);
  ~GroundConvexAlgorithm() override;
  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  void getAllContactManifolds(btManifoldArray& manifolds) override;

 private:
  void process_child(const btCollisionObjectWrapper* ground_wrap, const btCollisionObjectWrapper* other_wrap,
                     const btDispatcherInfo& info, btManifoldResult* result, bool test_boxes);
  void remove_child_algorithm();

  btCollisionAlgorithm* child_ = nullptr;  // the plane child's algorithm, made on first contact test
  HullPlaneAlgorithm* hull_ = nullptr;     // child_ when it is a hull-plane one
  btVector3 hull_center_{0, 0, 0};         // bounding sphere of the hull's box, hull frame
  btScalar hull_radius_ = 0;
  int revision_ = 0;
  bool swapped_;  // the ground is body1
};

// Creates GroundConvexAlgorithm when the compound side is the ground, else Bullet's (`fallback`).
struct GroundConvexCreateFunc : public btCollisionAlgorithmCreateFunc {
  btCollisionAlgorithmCreateFunc* fallback = nullptr;
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;
};

// Registers `create` for compound-compound pairs and `ground_hull` / `hull_ground` for
// compound-hull / hull-compound pairs with `dispatcher`, keeping `config`'s as their fallbacks;
// false (nothing registered) when `config` lacks one.
bool install_ground_compound_algorithm(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                                       GroundCompoundCreateFunc& create, GroundConvexCreateFunc& ground_hull,
                                       GroundConvexCreateFunc& hull_ground);

// Bullet's btCompoundCollisionAlgorithm for a compound with a dynamic tree (a mesh's hulls, one
// per OBJ object, nested in a link's compound) against the ground plane, on the same terms as
// GroundCompoundAlgorithm: the same per-child algorithms, made when first reached, the same
// refresh (child index order), leaf order and side of the result; with finite, near poses the
// tree and box tests (which cannot fail against the plane's unbounded box) are left out and a
// hull child that keeps no contact and is out of reach is skipped; otherwise every test runs.
class CompoundPlaneAlgorithm : public GroundPassAlgorithm {
 public:
  CompoundPlaneAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                         const btCollisionObjectWrapper* body1, bool swapped);
  ~CompoundPlaneAlgorithm() override;
  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  void getAllContactManifolds(btManifoldArray& manifolds) override;

 private:
  struct Child {
    btCollisionAlgorithm* algo = nullptr;
    HullPlaneAlgorithm* hull = nullptr;  // algo when it is a hull-plane one
    btVector3 center{0, 0, 0};           // bounding sphere of the hull's box, compound frame
    btScalar radius = 0;
  };
  void reset_children(const btCompoundShape* compound);
  void process_child(const btCollisionObjectWrapper* compound_wrap, const btCollisionObjectWrapper* plane_wrap, int k,
                     const btDispatcherInfo& info, btManifoldResult* result, bool test_boxes);
  void remove_child_algorithms();

  std::vector<Child> children_;  // per child of the compound
  std::vector<int> leaf_order_;  // the tree's leaves in Bullet's order
  int revision_ = 0;
  bool swapped_;  // the compound is body1
};

// Creates CompoundPlaneAlgorithm for a compound with a tree, else Bullet's (`fallback`).
struct CompoundPlaneCreateFunc : public btCollisionAlgorithmCreateFunc {
  btCollisionAlgorithmCreateFunc* fallback = nullptr;
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;
};

// Registers the two create functions (compound-plane, plane-compound) with `dispatcher`, with
// `config`'s as their fallbacks; false (nothing registered) when `config` lacks one.
bool install_compound_plane_algorithm(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                                      CompoundPlaneCreateFunc& compound_plane, CompoundPlaneCreateFunc& plane_compound);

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

  // Shapeless links have no collider (see World::Impl::build_colliders), and Bullet drops a constraint
  // whose island id is -1. A multibody's colliders always form one island, so the island of
  // the nearest ancestor (else any link) that has a collider is this joint's island.
  int getIslandIdA() const override { return island_of(m_bodyA, m_linkA); }
  int getIslandIdB() const override { return island_of(m_bodyB, m_linkB); }
  const btCollisionObject* anchor = nullptr;  // any robot collider (all share one island)

  int island_of(const btMultiBody* mb, int link) const;

  // Rows only for the limits reached (see the class comment), filled against body A only.
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  // Called by ContactSolver before the joint rows: which rows this step needs, and their unit
  // responses asked of the solver's lane pass (filled in before createConstraintRows runs).
  void request_responses(ContactSolver& solver);

 private:
  void prepare_rows();
  std::vector<btScalar> upper_jacobian_;
  std::vector<btScalar> delta_[2];  // unit responses from the lane pass, when have_delta_
  bool need_[2] = {false, false};
  bool prepared_ = false, have_delta_[2] = {false, false};
};

}  // namespace world_detail

struct World::Impl {
  std::shared_ptr<const RobotModel> robot;
  PhysicsOptions options;
  const RobotModel::Impl* model = nullptr;

  btDefaultCollisionConfiguration collision_config;
  world_detail::HullPlaneCreateFunc hull_plane_cf, plane_hull_cf;  // before the dispatcher that uses them
  world_detail::GroundCompoundCreateFunc ground_compound_cf;
  world_detail::GroundConvexCreateFunc ground_hull_cf, hull_ground_cf;
  world_detail::CompoundPlaneCreateFunc compound_plane_cf, plane_compound_cf;
  btCollisionDispatcher dispatcher{&collision_config};
  world_detail::OverlapFilter filter;
  world_detail::RobotPairCache pair_cache;
  world_detail::RobotBroadphase broadphase{&pair_cache};
  world_detail::ContactSolver solver;  // Bullet's multibody solver, contact rows built in lanes
  std::unique_ptr<world_detail::RobotWorld> world;

  btStaticPlaneShape ground_plane{btVector3(0, 0, 1), 0};
  btCompoundShape ground_compound;
  btCollisionObject ground;

  std::unique_ptr<btMultiBody> mb;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCompoundShape>> compounds;
  std::vector<std::unique_ptr<world_detail::LinkCollider>> colliders;
  std::vector<std::unique_ptr<world_detail::LimitConstraint>> limits;
  // dc_motor and position actuators (torque motors have none); actuator_of[i] indexes it for
  // motor i, -1 for a torque motor.
  std::vector<std::unique_ptr<world_detail::ActuatorConstraint>> actuators;
  std::vector<int> actuator_of;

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

  // Build stages, called in this order by build() (the order fixes Bullet's object ids).
  void build();                                            // world.cpp: solver, ground, stages, caches
  void build_collision_filter();                           // world_collision.cpp: allowed_pairs
  std::vector<int> build_bodies();                         // world_bodies.cpp: returns each body's root link
  void build_colliders(const std::vector<int>& body_root);  // world_collision.cpp
  void build_limits();                                     // world_limits.cpp
  void build_actuators();                                  // world_actuators.cpp

  void correct_damping();  // world_bodies.cpp
  void refresh();
  void check_finite();
  void clear_contacts();
  // World COM velocity and angular velocity of original link `link` (world frame).
  void link_velocity(int link, btVector3& v, btVector3& w);
};

}  // namespace selfmodel
