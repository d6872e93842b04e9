#pragma once
// Private: the contact rows of Bullet's multibody solver, built faster with the same bits.
//
// btMultiBodyConstraintSolver builds three rows per contact point of the robot with the ground
// (the normal and two friction directions), and for each row walks from the link to the root
// for its Jacobian (fillConstraintJacobianMultiDof) and runs the articulated body's unit-impulse
// response over every link (calcAccelerationDeltasMultiDof, which also inverts the base's 6x6
// inertia anew each time). ContactSolver builds a point's rows together: one walk and one
// response pass whose operands are 4-lane vectors, lane k being row k, with every lane's
// floating-point operations those of Bullet 3.24 in Bullet's order (so each lane rounds exactly
// as Bullet's scalar code does); the base's inverse inertia blocks once per row construction;
// and no downward step for links off the point's path to the root whose parent is a link (their
// terms are exact zeros that leave the parent's sums unchanged). The joint-limit rows
// (LimitConstraint) and the actuators' rows (ActuatorConstraint) get their unit responses from the
// same pass, four rows at a time. Robot-ground
// and robot-robot manifolds with the robot as body A take the lanes; the others (rolling or
// spinning friction, a rigid body, articulated warm starting, friction-direction caching,
// kinematic links) go to Bullet's own code, in the same order.
#include <vector>

#include "sim/bullet.hpp"

namespace selfmodel {
namespace world_detail {

class LimitConstraint;

/// btMultiBodyConstraint::fillMultiBodyConstraint for a joint row with Jacobian `jac` (6 +
/// dofs) and its unit response `delta` precomputed (ContactSolver::request_response), filled
/// against body A only (B the solver's fixed body; zero normals and positions, no position
/// error, relaxation 1), in Bullet's operations, so the numbers are those of Bullet's own fill.
/// The right-hand side is left to the caller. Returns the row's relative velocity J·v. Used by
/// the limit and actuator rows (defined in world_limits.cpp).
btScalar fill_joint_row(btMultiBody* body_a, int link_a, int link_b, btMultiBodySolverConstraint& c,
                        btMultiBodyJacobianData& data, const btScalar* jac, const btScalar* delta,
                        btScalar upper_limit);

/// Four doubles operated on lane by lane (GCC vector extension).
using Lanes = double __attribute__((vector_size(32)));
/// A 3-vector per lane.
struct LaneVec3 {
  Lanes x, y, z;
};
/// A spatial vector per lane: `top` and `bottom` as in Bullet's btSpatial*Vector.
struct LaneSpatial {
  LaneVec3 top, bottom;
};

class ContactSolver : public btMultiBodyConstraintSolver {
 public:
  /// Test hooks, per thread and off by default: `use_bullet_rows` sends every manifold to
  /// Bullet's own row construction; `row_log`, when set, receives each contact row's numbers
  /// (and the solver's Jacobian and unit-response arrays) after every row construction.
  static thread_local bool use_bullet_rows;
  static thread_local std::vector<double>* row_log;
  /// Contact points whose rows were built in lanes, and joint-row unit responses computed in
  /// lanes (request_response), this thread.
  static thread_local long lane_points, lane_responses;

  /// During a row construction, before the joint rows (LimitConstraint, ActuatorConstraint): asks for the unit
  /// response `delta` (6 + dofs) of `mb` to the joint-space Jacobian `jac` acting at `link`,
  /// computed in lanes with the other requests before the joint rows are built. False if the
  /// lane path does not apply to `mb` (the caller then uses Bullet's own row filling).
  bool request_response(const btMultiBody* mb, int link, const btScalar* jac, btScalar* delta);

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) override;

 private:
  // What the unit-impulse response needs of one multibody, constant during a row construction.
  struct Body {
    const btMultiBody* mb = nullptr;
    bool usable = false;       // links, no kinematic link: the lane path applies
    bool base_static = false;  // isBaseStaticOrKinematic()
    bool inertia_valid = false;
    btMatrix3x3 inv_upper_left, inv_upper_right, inv_lower_left, inv_lower_right;  // base 6x6 inverse
  };
  const Body& body(const btMultiBody* mb);
  bool lane_path_applies(btPersistentManifold* manifold, const btContactSolverInfo& info);
  void convert_manifold(btPersistentManifold* manifold, const btContactSolverInfo& info);
  void fill_jacobians(const btMultiBody& mb, int link, const btVector3& point, const LaneVec3& dir, Lanes* jac);
  void unit_responses(const Body& b, const int* links, int count, const Lanes* jac, Lanes* delta);
  void answer_requests();
  void size_scratch(const btMultiBody& mb);
  void log_rows() const;

  struct Request {
    const btMultiBody* mb;
    int link;
    const btScalar* jac;
    btScalar* delta;
  };
  std::vector<Body> bodies_;
  std::vector<Request> requests_;
  // Scratch: Jacobians and responses (6 + dofs lanes per side), the walk's frames.
  std::vector<Lanes> jac_, delta_, y_, results_;
  std::vector<LaneVec3> n_local_;
  std::vector<btVector3> p_local_, n_ang_local_;
  std::vector<LaneSpatial> force_, accel_;
  std::vector<int> path_;
  std::vector<char> on_path_;
};

}  // namespace world_detail
}  // namespace selfmodel
