#pragma once
// Private: the actuator models other than an ideal torque source (docs/robots.md, "Actuators"),
// as one Bullet multibody constraint per motor. The torque of a DC motor's torque–speed line and
// of a servo's PD loop depends on the joint velocity; applied as an explicit force at the start
// of a 4 ms substep it is unstable for the light links of a servo robot (the time constant
// J·ω₀/τ_stall of a 0.1 kg shin is ~1 ms), so each is posed as a soft velocity constraint that
// Bullet's solver meets implicitly (backward Euler): the solved impulse is the impulse of the
// linear torque law evaluated at the end-of-substep velocity, clipped to the motor's limits.
#include <vector>

#include "selfmodel/sim/robot_model.hpp"
#include "sim/bullet.hpp"

namespace selfmodel::world_detail {

class ContactSolver;

/// One motor's actuator as a constraint on its joint coordinate. Rows are rebuilt by Bullet at
/// every substep from the current q and ω, so the law is evaluated at the substep rate.
class ActuatorConstraint : public btMultiBodyConstraint {
 public:
  /// `link`: Bullet link of the motor's joint (1 DoF); `max_torque`: the motor's limit (N·m).
  ActuatorConstraint(btMultiBody* mb, int link, const ActuatorInfo& actuator, double max_torque);

  /// Sets the command for the coming control step (a clipped to [−1, 1]) and starts summing the
  /// impulses of its substeps.
  void begin_step(double action);
  /// Ends the control step: the mean torque over its substeps of length `h` (N·m).
  double end_step(double h);
  /// Forgets the impulses of an interrupted step (reset).
  void clear();

  void finalizeMultiDof() override;
  int getIslandIdA() const override { return anchor ? anchor->getIslandTag() : -1; }
  int getIslandIdB() const override { return getIslandIdA(); }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}
  /// Called by ContactSolver before the joint rows: asks for this row's unit response from the
  /// solver's lane pass (filled in before createConstraintRows runs).
  void request_response(ContactSolver& solver);

  const btCollisionObject* anchor = nullptr;  // any robot collider (all share one island)

 private:
  // One solver row on the joint: filled against body A by Bullet (effective mass, current
  // velocity), then made soft by make_soft.
  struct Row {
    btMultiBodySolverConstraint* c;
    double vel;       // joint velocity before the solve (rad/s)
    double inv_mass;  // J M⁻¹ Jᵀ of the joint coordinate
  };
  Row fill_row(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data, const btContactSolverInfo& info,
               int row);
  // Drives the joint velocity towards v_target with the softness of a damper of coefficient
  // c_impulse (impulse per unit velocity error: h · gain), impulse clipped to [lower, upper]
  // (N·m·s).
  static void make_soft(const Row& r, double v_target, double c_impulse, double lower, double upper);
  void add_applied_impulses();

  ActuatorInfo actuator_;
  double max_torque_ = 0.0;
  double action_ = 0.0;
  double impulse_sum_ = 0.0;
  int rows_built_ = 0;  // substeps of this control step whose rows were built
  std::vector<btScalar> delta_;  // the row's unit response from the lane pass, when have_delta_
  bool have_delta_ = false;
};

}  // namespace selfmodel::world_detail
