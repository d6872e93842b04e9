// BulletEnv: the env layer's single robot gives exactly what its World and StateObserver give.
#include "selfmodel/env/bullet_env.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "selfmodel/env/state_observer.hpp"
#include "selfmodel/sim/world.hpp"

using namespace selfmodel;

TEST(BulletEnv, MatchesItsWorldAndObserverStepByStep) {
  auto robot = load_robot("hopper");
  const StateLayout layout(*robot, StateOptions{});
  BulletEnv env(robot, PhysicsOptions{}, layout);
  World world(robot, PhysicsOptions{});
  StateObserver observer(*robot, layout);
  ObserverMemory memory;
  Rng r1(5), r2(5);
  env.reset(ResetMode::kNoisy, r1);
  world.reset(ResetMode::kNoisy, r2);
  observer.begin_episode(world, memory);
  EXPECT_EQ(env.layout().signature(), layout.signature());
  EXPECT_EQ(env.robot().name(), "hopper");
  Eigen::VectorXd a(3), s1(layout.dim()), s2(layout.dim());
  RobotReading reading;
  Eigen::VectorXd q(3), tau(3), contacts(1);
  for (int t = 0; t < 30; ++t) {
    a << std::sin(0.3 * t), -0.5, std::cos(0.2 * t);
    ASSERT_TRUE(env.step(a));
    world.step(a);
    env.observe(s1);
    observer.observe(world, memory, s2);
    ASSERT_EQ(s1, s2) << "step " << t;
    env.read(reading);
    world.motor_positions(q);
    world.applied_torques(tau);
    world.foot_contacts(contacts);
    EXPECT_EQ(reading.position, world.torso_position());
    EXPECT_EQ(reading.rpy, world.torso_rpy());
    EXPECT_EQ(reading.linear_velocity, world.torso_linear_velocity());
    EXPECT_EQ(reading.q, q);
    EXPECT_EQ(reading.torques, tau);
    EXPECT_EQ(reading.contacts, contacts);
  }
}

TEST(BulletEnv, NullRobotIsACallerMistake) {
  auto robot = load_robot("hopper");
  EXPECT_THROW(BulletEnv(nullptr, PhysicsOptions{}, StateLayout(*robot, StateOptions{})), std::invalid_argument);
}
