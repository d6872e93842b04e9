// ContactSolver (src/sim/world_contact_rows.cpp) builds the contact rows of a point in lanes;
// they must be Bullet's own rows bit for bit. Two worlds of the same robot take the same random
// actions, one with the lane rows and one with Bullet's (ContactSolver::use_bullet_rows); after
// every step's row construction the rows' numbers, the Jacobians and the unit-impulse responses
// (ContactSolver::row_log), the joint-limit rows (whose unit responses ContactSolver also
// computes in lanes), and then the robots' states, must have the same bytes. A lane whose
// rounding differed from Bullet's scalar code by one operation shows here within a few steps.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "selfmodel/sim/world.hpp"
#include "sim/world_impl.hpp"

using namespace selfmodel;
using world_detail::ContactSolver;

namespace {

std::vector<double> snapshot(const World& w) {
  const int m = w.robot().num_motors();
  Eigen::VectorXd q(m), qd(m);
  w.motor_positions(q);
  w.motor_velocities(qd);
  std::vector<double> s(q.data(), q.data() + m);
  s.insert(s.end(), qd.data(), qd.data() + m);
  for (double v : w.torso_position()) s.push_back(v);
  for (double v : w.torso_orientation()) s.push_back(v);
  for (double v : w.torso_linear_velocity()) s.push_back(v);
  for (double v : w.torso_angular_velocity()) s.push_back(v);
  return s;
}

bool same_bytes(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

struct Counts {
  long lane_points = 0, lane_responses = 0, steps_with_rows = 0;
};

// Steps `steps` random actions through a lane world and a Bullet-rows world; the first step
// whose rows or state differ fails the test.
Counts compare(const std::string& robot, int steps, std::uint64_t seed) {
  auto model = load_robot(robot);
  World lanes(model), bullet(model);
  Rng rng_a(seed), rng_b(seed), actions(seed + 1);
  lanes.reset(ResetMode::kNoisy, rng_a);
  bullet.reset(ResetMode::kNoisy, rng_b);
  Eigen::VectorXd a(model->num_motors());
  std::vector<double> log_lanes, log_bullet;
  Counts counts;
  const long points_before = ContactSolver::lane_points, responses_before = ContactSolver::lane_responses;
  for (int t = 0; t < steps; ++t) {
    for (int j = 0; j < a.size(); ++j) a[j] = actions.uniform(-1, 1);
    log_lanes.clear();
    log_bullet.clear();
    ContactSolver::row_log = &log_lanes;
    ContactSolver::use_bullet_rows = false;
    lanes.step(a);
    const long points_mid = ContactSolver::lane_points, responses_mid = ContactSolver::lane_responses;
    ContactSolver::row_log = &log_bullet;
    ContactSolver::use_bullet_rows = true;
    bullet.step(a);
    ContactSolver::row_log = nullptr;
    ContactSolver::use_bullet_rows = false;
    EXPECT_EQ(points_mid, ContactSolver::lane_points) << "Bullet's rows were asked for, lanes ran";
    EXPECT_EQ(responses_mid, ContactSolver::lane_responses) << "Bullet's joint rows were asked for, lanes ran";
    if (!same_bytes(log_lanes, log_bullet)) {
      ADD_FAILURE() << robot << ": contact rows differ from Bullet's at step " << t << " (" << log_lanes.size()
                    << " vs " << log_bullet.size() << " numbers)";
      return counts;
    }
    if (!same_bytes(snapshot(lanes), snapshot(bullet))) {
      ADD_FAILURE() << robot << ": state differs from Bullet's rows' at step " << t;
      return counts;
    }
    if (log_lanes.size() > 8) ++counts.steps_with_rows;
  }
  counts.lane_points = ContactSolver::lane_points - points_before;
  counts.lane_responses = ContactSolver::lane_responses - responses_before;
  return counts;
}

}  // namespace

// Fixed-base planar robots (root joints as links), floating bases (the base's inverse inertia
// path), Humanoid's self-collisions (robot-robot manifolds, Bullet's path, interleaved with the
// lanes'), Laikago's merged links and hull contacts; quadruped12 and laikago_position with a
// servo row on every joint (ActuatorConstraint, lane responses every substep).
TEST(ContactRows, LaneRowsAreBulletsRowsBitForBit) {
  for (const char* robot :
       {"hopper", "walker2d", "half_cheetah", "ant", "humanoid", "laikago", "quadruped12", "laikago_position"}) {
    SCOPED_TRACE(robot);
    const Counts c = compare(robot, 400, 3);
    // The comparison means something only if the lanes built rows (random actions make every
    // robot touch the ground within the first steps).
    EXPECT_GT(c.lane_points, 100) << robot;
    EXPECT_GT(c.steps_with_rows, 100) << robot;
    if (std::string(robot) != "laikago") {  // Laikago's limits stay unreached
      EXPECT_GT(c.lane_responses, 50) << robot;
    }
  }
}

TEST(ContactRows, BulletRowsSwitchReachesEveryManifold) {
  // With the switch on, no point is built in lanes: the reference above is Bullet's own code.
  auto model = load_robot("ant");
  World w(model);
  Rng rng(1);
  w.reset(ResetMode::kNoisy, rng);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(model->num_motors());
  ContactSolver::use_bullet_rows = true;
  const long before = ContactSolver::lane_points;
  for (int t = 0; t < 50; ++t) w.step(a);
  ContactSolver::use_bullet_rows = false;
  EXPECT_EQ(before, ContactSolver::lane_points);
  for (int t = 0; t < 50; ++t) w.step(a);
  EXPECT_GT(ContactSolver::lane_points, before);
}
