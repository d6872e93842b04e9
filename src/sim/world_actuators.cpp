// The dc_motor and position actuators as soft joint-velocity constraints (sim/actuator.hpp).
//
// A linear torque law τ = g·(v* − ω) (a damper of gain g towards a target velocity v*) integrated
// implicitly over a substep h gives the impulse λ = (1/m + 1/(h g))⁻¹ · (v* − ω), where m is the
// joint's effective mass (J M⁻¹ Jᵀ)⁻¹ and ω the velocity at the start of the substep: Bullet's
// solver computes exactly this for a row with Jacobian e_dof, velocity target v*, diagonal
// (1/m + cfm)⁻¹ and cfm = 1/(h g). Both actuators are such laws:
//   position: τ = kp (q* − q − h ω') − kd ω' = (h kp + kd) · (kp (q* − q)/(h kp + kd) − ω'),
//             the "stable PD" form, with the target velocity clipped to ±max_speed and the
//             impulse to ±max_torque·h;
//   dc_motor: the torque–speed line τ = τ_s (1 − ω'/ω₀) in the commanded direction s is the
//             damper g = τ_s/ω₀ towards v* = s·ω₀; the impulse is clipped to the command
//             |a|·τ_s·h in that direction and to the stall torque against it; with the motor's
//             own viscous damping the row's gain and target follow the regime (see below).
#include <algorithm>
#include <cmath>

#include "sim/actuator.hpp"
#include "sim/world_impl.hpp"

namespace selfmodel::world_detail {

namespace {
constexpr int kRows = 1;
}  // namespace

ActuatorConstraint::ActuatorConstraint(btMultiBody* mb, int link, const ActuatorInfo& actuator, double max_torque)
    : btMultiBodyConstraint(mb, mb, link, mb->getLink(link).m_parent, kRows, true,
                            MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR),
      actuator_(actuator),
      max_torque_(max_torque) {
  finalizeMultiDof();
}

void ActuatorConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  const int offset = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  for (int r = 0; r < getNumRows(); ++r) jacobianA(r)[offset] = 1;
  m_numDofsFinalized = m_jacSizeBoth;
}

void ActuatorConstraint::begin_step(double action) {
  action_ = std::clamp(action, -1.0, 1.0);
  impulse_sum_ = 0.0;
  rows_built_ = 0;
}

void ActuatorConstraint::add_applied_impulses() {
  for (int r = 0; r < getNumRows(); ++r) impulse_sum_ += getAppliedImpulse(r);
}

double ActuatorConstraint::end_step(double h) {
  if (rows_built_ > 0) add_applied_impulses();  // the last substep's solve
  const double tau = rows_built_ > 0 ? impulse_sum_ / (h * rows_built_) : 0.0;
  impulse_sum_ = 0.0;
  rows_built_ = 0;
  return tau;
}

void ActuatorConstraint::clear() {
  for (int r = 0; r < getNumRows(); ++r) internalSetAppliedImpulse(r, 0);
  impulse_sum_ = 0.0;
  rows_built_ = 0;
}

ActuatorConstraint::Row ActuatorConstraint::fill_row(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                                     const btContactSolverInfo& info, int row) {
  btMultiBodySolverConstraint& c = rows.expandNonInitializing();
  c.m_solverBodyIdA = -1;
  c.m_solverBodyIdB = data.m_fixedBodyId;
  c.m_orgConstraint = this;
  c.m_orgDofIndex = row;
  // Filled against body A only (as LimitConstraint does): body B is the same multibody with a
  // zero Jacobian and would only cost a second unit-impulse response. The response comes from
  // ContactSolver's lane pass when it computed it, else from Bullet's fillMultiBodyConstraint.
  const bool have_delta = have_delta_;
  have_delta_ = false;
  btScalar vel;
  if (have_delta) {
    vel = fill_joint_row(m_bodyA, m_linkA, m_linkB, c, data, jacobianA(row), delta_.data(), 0);
  } else {
    const btVector3 zero(0, 0, 0);
    btMultiBody* const body_b = m_bodyB;
    m_bodyB = nullptr;
    vel = fillMultiBodyConstraint(c, data, jacobianA(row), nullptr, zero, zero, zero, zero, 0, info, 0, 0);
    m_bodyB = body_b;
  }
  c.m_contactNormal1.setZero();
  c.m_contactNormal2.setZero();
  c.m_relpos1CrossNormal.setZero();
  c.m_relpos2CrossNormal.setZero();
  c.m_angularComponentA.setZero();
  c.m_angularComponentB.setZero();
  return {&c, vel, c.m_jacDiagABInv > 0 ? 1.0 / c.m_jacDiagABInv : 0.0};
}

void ActuatorConstraint::request_response(ContactSolver& solver) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  delta_.resize(static_cast<std::size_t>(m_bodyA->getNumDofs() + 6));
  have_delta_ = solver.request_response(m_bodyA, m_linkA, jacobianA(0), delta_.data());
}

void ActuatorConstraint::make_soft(const Row& r, double v_target, double c_impulse, double lower, double upper) {
  btMultiBodySolverConstraint& c = *r.c;
  const double cfm = 1.0 / c_impulse;
  const double diag = 1.0 / (r.inv_mass + cfm);
  c.m_jacDiagABInv = diag;
  c.m_cfm = cfm * diag;  // Bullet's row form: Δλ = rhs − cfm·λ − diag·(J Δv)
  c.m_rhs = diag * (v_target - r.vel);
  c.m_rhsPenetration = 0;
  c.m_lowerLimit = lower;
  c.m_upperLimit = upper;
}

void ActuatorConstraint::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                              const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (rows_built_ > 0) add_applied_impulses();  // the previous substep's solve
  ++rows_built_;
  const double h = info.m_timeStep;
  const double tau_h = max_torque_ * h;
  const ActuatorInfo& a = actuator_;
  if (a.type == ActuatorType::kPosition) {
    const double q = m_bodyA->getJointPos(m_linkA);
    const double target = a.range_lower + 0.5 * (action_ + 1.0) * (a.range_upper - a.range_lower);
    const double gain = h * a.kp + a.kd;  // N·m·s/rad
    const double v_target = std::clamp(a.kp * (target - q) / gain, -a.max_speed, a.max_speed);
    make_soft(fill_row(rows, data, info, 0), v_target, h * gain, -tau_h, tau_h);
  } else {  // kDcMotor
    const double s = action_ < 0 ? -1.0 : 1.0;
    const double command = std::abs(action_) * tau_h;
    const double lower = s > 0 ? -tau_h : -command;
    const double upper = s > 0 ? command : tau_h;
    const double g = max_torque_ / a.no_load_speed, v_line = s * a.no_load_speed;
    const Row row = fill_row(rows, data, info, 0);
    if (a.damping <= 0) {
      make_soft(row, v_line, h * g, lower, upper);
      return;
    }
    // With viscous damping b the law is τ = clip(g (v_line − ω′)) − b ω′: one damper of gain
    // g + b towards g v_line / (g + b) while the line part is within its limits, else the
    // damper b towards L / b for the limit L reached. Two rows on one joint would converge
    // slowly in 5 solver iterations, so the regime is chosen from this joint's own response
    // (effective mass m, free velocity v), exact for a joint alone.
    const double gb = g + a.damping, v_mix = g * v_line / gb;
    const double lambda = (v_mix - row.vel) / (row.inv_mass + 1.0 / (h * gb));
    const double line_impulse = h * g * (v_line - (row.vel + lambda * row.inv_mass));
    if (line_impulse >= lower && line_impulse <= upper) {
      make_soft(row, v_mix, h * gb, -BT_LARGE_FLOAT, BT_LARGE_FLOAT);
    } else {
      const double limit = (line_impulse < lower ? lower : upper) / h;
      make_soft(row, limit / a.damping, h * a.damping, -BT_LARGE_FLOAT, BT_LARGE_FLOAT);
    }
  }
}

}  // namespace selfmodel::world_detail

namespace selfmodel {

void World::Impl::build_actuators() {
  actuator_of.assign(model->motors.size(), -1);
  for (std::size_t i = 0; i < model->motors.size(); ++i) {
    const MotorInfo& m = model->motors[i];
    if (m.actuator.type == ActuatorType::kTorque) continue;
    auto c = std::make_unique<world_detail::ActuatorConstraint>(mb.get(), motor_link[i], m.actuator, m.max_torque);
    c->anchor = colliders.empty() ? nullptr : colliders.front().get();
    world->addMultiBodyConstraint(c.get());
    actuator_of[i] = static_cast<int>(actuators.size());
    actuators.push_back(std::move(c));
  }
}

}  // namespace selfmodel
