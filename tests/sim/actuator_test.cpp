// Actuator models (robot YAML `actuator:`): the DC motor's torque–speed line and the position
// servo against hand computation, speed limits, determinism, PyBullet robots untouched, and bad
// actuator blocks refused with the file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/sim/world.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {
const std::string kData = SELFMODEL_TEST_DATA_DIR;

struct Sample {
  double omega = 0, tau = 0, q = 0;
};

// One joint's (ω, τ, q) after each control step under a constant action vector.
std::vector<Sample> run(World& w, const Eigen::VectorXd& action, int steps, int joint) {
  std::vector<Sample> out;
  const int m = w.robot().num_motors();
  Eigen::VectorXd q(m), qd(m), tau(m);
  for (int t = 0; t < steps; ++t) {
    w.step(action);
    w.motor_positions(q);
    w.motor_velocities(qd);
    w.applied_torques(tau);
    out.push_back({qd[joint], tau[joint], q[joint]});
  }
  return out;
}

PhysicsOptions one_substep() {
  PhysicsOptions p;
  p.substeps = 1;  // then applied_torques is the torque of the one (implicit) substep
  return p;
}

// The DC motor's law at the end-of-substep speed ω (stall τ_s, no-load ω0, command a, damping b).
double dc_law(double a, double omega, double tau_s, double omega0, double b) {
  const double s = a < 0 ? -1.0 : 1.0;
  const double line = s * tau_s * (1.0 - s * omega / omega0);  // torque along s on the line
  const double lo = s > 0 ? -tau_s : -std::abs(a) * tau_s, hi = s > 0 ? std::abs(a) * tau_s : tau_s;
  return std::clamp(line, lo, hi) - b * omega;
}

fs::path write_robot(const std::string& name, const std::string& yaml) {
  const fs::path dir = fs::temp_directory_path() / "selfmodel_actuator_test";
  fs::create_directories(dir);
  fs::copy_file(kData + "/robots/flywheel.urdf", dir / "flywheel.urdf", fs::copy_options::overwrite_existing);
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << yaml;
  return p;
}

std::string load_error(const std::string& yaml) {
  try {
    load_robot(write_robot("bad", yaml).string());
  } catch (const RobotError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Actuator, DcMotorFollowsTheTorqueSpeedLine) {
  World w(load_robot(kData + "/robots/flywheel_dc.yaml"), one_substep());
  Eigen::VectorXd a(2);
  a << 1.0, 1.0;
  const auto s = run(w, a, 120, 0);
  const double tau_s = 2.0, w0 = 8.0;
  // Stall: from rest, one implicit step of h = 16.5 ms on J = 0.01 kg m² ends at
  // ω₁ = (h τ_s / J) / (1 + h τ_s / (J ω₀)) = 2.336 rad/s (Bullet's 0.04 link damping aside),
  // where the line gives τ_s (1 − ω₁/ω₀) = 1.416 N m.
  const double h = w.options().control_dt, J = 0.01, rise = h * tau_s / J;
  EXPECT_NEAR(s[0].omega, rise / (1 + rise / w0), 0.01 * w0);
  EXPECT_NEAR(s[0].tau, dc_law(1.0, s[0].omega, tau_s, w0, 0.0), 1e-9);
  bool passed_half = false;
  for (const Sample& x : s) {
    EXPECT_NEAR(x.tau, tau_s * (1.0 - x.omega / w0), 1e-9);  // the line, at every speed
    EXPECT_LE(x.omega, w0);                                    // never beyond no-load
    if (std::abs(x.omega - 0.5 * w0) < 0.3) {                  // half speed: half the stall torque
      passed_half = true;
      EXPECT_NEAR(x.tau, 0.5 * tau_s, 0.3 * tau_s / w0 + 1e-9);
    }
  }
  EXPECT_TRUE(passed_half);
  EXPECT_GT(s.back().omega, 0.97 * w0);  // no-load: it reaches (nearly) ω0 ...
  EXPECT_LT(s.back().tau, 0.03 * tau_s);  // ... where the torque vanishes
}

TEST(Actuator, DcMotorPartialCommandBrakingAndDamping) {
  World w(load_robot(kData + "/robots/flywheel_dc.yaml"), one_substep());
  Eigen::VectorXd a(2);
  a << 0.5, 0.5;
  const double tau_s = 2.0, w0 = 8.0;
  for (const Sample& x : run(w, a, 80, 0))  // the command, until the line cuts it
    EXPECT_NEAR(x.tau, dc_law(0.5, x.omega, tau_s, w0, 0.0), 1e-9);
  Eigen::VectorXd b(2);
  b << -1.0, -1.0;
  const auto brake = run(w, b, 5, 0);  // moving forward, commanded backward: full stall torque
  int braking = 0;
  for (const Sample& x : brake) {
    EXPECT_NEAR(x.tau, dc_law(-1.0, x.omega, tau_s, w0, 0.0), 1e-9);
    if (x.omega > 0) {
      ++braking;
      EXPECT_NEAR(x.tau, -tau_s, 1e-9);
    }
  }
  EXPECT_GE(braking, 1);
  World w2(load_robot(kData + "/robots/flywheel_dc.yaml"), one_substep());
  for (const Sample& x : run(w2, a, 60, 1))  // wheel_b: the line minus 0.05 ω
    EXPECT_NEAR(x.tau, dc_law(0.5, x.omega, tau_s, w0, 0.05), 1e-9);
}

TEST(Actuator, PositionServoReachesAStepTargetWithinItsSpeedLimit) {
  const double max_speed = 7.48, dt = PhysicsOptions{}.control_dt;  // 4 substeps, as every robot
  // wheel_a (a heavy 0.01 kg m² disc): a = 0.5 targets -2 + 0.75 * 4 = 1 rad; wheel_b (a
  // shin-like 2e-4 kg m²): a = -0.5 targets -3 + 0.25 * 6 = -1.5 rad. Stated time: the distance
  // at max_speed, plus the linear PD's 2 % settling time (8 J / kd underdamped, 4 kd / kp
  // overdamped), plus 0.05 s.
  Eigen::VectorXd a(2);
  a << 0.5, -0.5;
  const double kp = 12.0, kd = 0.14;
  for (int j = 0; j < 2; ++j) {
    World wj(load_robot(kData + "/robots/flywheel_servo.yaml"));
    const double target = j == 0 ? 1.0 : -1.5, J = j == 0 ? 0.01 : 2e-4;
    const auto s = run(wj, a, 80, j);
    const double settle = std::max(8 * J / kd, 4 * kd / kp);
    const int deadline = static_cast<int>(std::ceil((std::abs(target) / max_speed + settle + 0.05) / dt));
    ASSERT_LT(deadline, 80);
    for (std::size_t t = 0; t < s.size(); ++t) {
      EXPECT_LE(std::abs(s[t].omega), max_speed * (1 + 1e-9)) << "joint " << j << " step " << t;
      EXPECT_LE(std::abs(s[t].tau), 1.08 * (1 + 1e-9));
      if (static_cast<int>(t) >= deadline) {
        EXPECT_NEAR(s[t].q, target, 0.02 * std::abs(target)) << "joint " << j << " step " << t;
      }
    }
    // It moves at the speed limit on the way (the servo saturates, as a hobby servo does).
    double fastest = 0;
    for (const Sample& x : s) fastest = std::max(fastest, std::abs(x.omega));
    EXPECT_GT(fastest, 0.9 * max_speed) << "joint " << j;
  }
}

TEST(Actuator, PositionServoIsAnImplicitPdLoop) {
  // The PD law at one substep, implicit in the end-of-substep state: τ = kp (q* − q′) − kd ω′
  // for small errors (no clipping), where q′ = q + h ω′.
  World w(load_robot(kData + "/robots/flywheel_servo.yaml"), one_substep());
  Eigen::VectorXd a(2);
  a << 0.01, 0.0;  // wheel_a: target 0.02 rad, a small step (below the speed and torque limits)
  const double h = w.options().control_dt, kp = 12.0, kd = 0.14;
  for (const Sample& x : run(w, a, 30, 0)) {
    const double law = kp * (0.02 - (x.q - h * x.omega) - h * x.omega) - kd * x.omega;
    // q after the step = q_before + h ω' (semi-implicit Euler), so q_before = x.q − h ω'.
    EXPECT_NEAR(x.tau, law, 1e-9);
  }
}

TEST(Actuator, QuadrupedServosNeverReachTheSimulatorClamp) {
  for (const char* robot : {"quadruped4", "quadruped8", "quadruped12"}) {
    World w(load_robot(robot));
    Rng rng(7);
    const int m = w.robot().num_motors();
    Eigen::VectorXd a(m), qd(m);
    double fastest = 0;
    for (int e = 0; e < 5; ++e) {
      w.reset(ResetMode::kNoisy, rng);
      for (int t = 0; t < 100; ++t) {
        for (int j = 0; j < m; ++j) a[j] = rng.uniform(-1, 1);
        w.step(a);
        ASSERT_TRUE(w.numerically_ok()) << robot;
        w.motor_velocities(qd);
        fastest = std::max(fastest, qd.cwiseAbs().maxCoeff());
      }
    }
    EXPECT_LT(fastest, 50.0) << robot;  // Bullet clamps at 100 rad/s; torque motors sat there
  }
}

TEST(Actuator, LaikagoRunsWithPositionActuators) {
  // A user's mesh robot with the same keys: random target angles for 200 steps stay finite and
  // below the clamp, and the torques respect the 30 N m limit.
  World w(load_robot("laikago_position"));
  Rng rng(11);
  w.reset(ResetMode::kNoisy, rng);
  Eigen::VectorXd a(12), qd(12), tau(12);
  for (int t = 0; t < 200; ++t) {
    for (int j = 0; j < 12; ++j) a[j] = rng.uniform(-1, 1);
    w.step(a);
    ASSERT_TRUE(w.numerically_ok()) << t;
    w.motor_velocities(qd);
    w.applied_torques(tau);
    EXPECT_LT(qd.cwiseAbs().maxCoeff(), 99.0) << t;
    EXPECT_LE(tau.cwiseAbs().maxCoeff(), 30.0 * (1 + 1e-9)) << t;
  }
}

TEST(Actuator, ServoRobotIsDeterministic) {
  auto go = [](std::uint64_t seed) {
    World w(load_robot("quadruped12"));
    Rng rng(seed);
    w.reset(ResetMode::kNoisy, rng);
    Eigen::VectorXd a(12), q(12), tau(12);
    std::vector<double> out;
    for (int t = 0; t < 60; ++t) {
      for (int j = 0; j < 12; ++j) a[j] = rng.uniform(-1, 1);
      w.step(a);
      w.motor_positions(q);
      w.applied_torques(tau);
      out.insert(out.end(), q.data(), q.data() + 12);
      out.insert(out.end(), tau.data(), tau.data() + 12);
    }
    return out;
  };
  const auto a = go(3), b = go(3), c = go(4);
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
  EXPECT_NE(0, std::memcmp(a.data(), c.data(), a.size() * sizeof(double)));
}

TEST(Actuator, LocomotionRobotsKeepTorqueActuators) {
  for (const char* robot : {"hopper", "walker2d", "half_cheetah", "ant", "humanoid", "laikago"})
    for (const MotorInfo& m : load_robot(robot)->motors()) EXPECT_EQ(m.actuator.type, ActuatorType::kTorque) << robot;
  for (const MotorInfo& m : load_robot("quadruped12")->motors()) {
    EXPECT_EQ(m.actuator.type, ActuatorType::kPosition);
    EXPECT_DOUBLE_EQ(m.max_torque, 1.08);
  }
}

TEST(Actuator, BadActuatorBlocksAreRefusedWithFileLineAndKey) {
  const std::string head = "urdf: flywheel.urdf\ncollision: {self_collision: false}\n";
  struct Case {
    std::string yaml, expect;
  };
  const std::vector<Case> cases = {
      {head + "actuator: {type: dc_motor, no_load_speed: 8}\nmotors:\n  - {joint: axle_a, max_torque: -2}\n",
       "max_torque of 'axle_a' must be > 0"},
      {head + "actuator: {type: dc_motor, no_load_speed: 0}\nmotors:\n  - {joint: axle_a, max_torque: 2}\n",
       "actuator.no_load_speed of 'axle_a' must be > 0"},
      {head + "actuator: {type: dc_motor}\nmotors:\n  - {joint: axle_a, max_torque: 2}\n", "needs 'no_load_speed'"},
      {head + "actuator: {type: stepper}\nmotors:\n  - {joint: axle_a, max_torque: 2}\n",
       "must be torque, dc_motor or position (found 'stepper')"},
      {head + "motors:\n  - {joint: axle_a, max_torque: 2, actuator: {type: dc_motor, no_load_speed: 8, kp: 3}}\n",
       "actuator key 'kp' does not apply to a dc_motor actuator"},
      {head + "motors:\n  - {joint: axle_a, max_torque: 2, actuator: {type: position, kp: 3, max_speed: 5, range: [-200, 1]}}\n",
       "lies outside the joint limits"},
      {head + "motors:\n  - {joint: axle_a, max_torque: 2, actuator: {type: position, kp: -3, max_speed: 5}}\n",
       "actuator.kp of 'axle_a' must be > 0"},
      {head + "motors:\n  - {joint: axle_a, max_torque: 2, actuator: {type: position, kp: 3}}\n", "needs 'max_speed'"},
      {head + "motors:\n  - {joint: axle_a, max_torque: 2, actuator: {typo: 1}}\n", "unknown key 'typo' in actuator"},
      {head + "actuator: [1, 2]\nmotors:\n  - {joint: axle_a, max_torque: 2}\n", "actuator must be a mapping"},
  };
  for (const Case& c : cases) {
    const std::string err = load_error(c.yaml);
    EXPECT_NE(err.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << err;
    EXPECT_NE(err.find("bad.yaml:"), std::string::npos) << err;  // file and line
  }
}
