// BulletEnv: a World and its StateObserver, the env layer's single robot.
#include "selfmodel/env/bullet_env.hpp"

#include <stdexcept>

#include "selfmodel/env/state_observer.hpp"
#include "selfmodel/sim/world.hpp"

namespace selfmodel {

struct BulletEnv::Impl {
  Impl(std::shared_ptr<const RobotModel> robot, const PhysicsOptions& physics, const StateLayout& l)
      : layout(l), observer(*robot, l), world(std::move(robot), physics) {}
  StateLayout layout;
  StateObserver observer;
  World world;
  ObserverMemory memory;
};

BulletEnv::BulletEnv(std::shared_ptr<const RobotModel> robot, const PhysicsOptions& physics,
                     const StateLayout& layout) {
  if (!robot) throw std::invalid_argument("BulletEnv: robot is null");
  impl_ = std::make_unique<Impl>(std::move(robot), physics, layout);
}

BulletEnv::~BulletEnv() = default;
BulletEnv::BulletEnv(BulletEnv&&) noexcept = default;
BulletEnv& BulletEnv::operator=(BulletEnv&&) noexcept = default;

const RobotModel& BulletEnv::robot() const { return impl_->world.robot(); }

const StateLayout& BulletEnv::layout() const { return impl_->layout; }

void BulletEnv::reset(ResetMode mode, Rng& rng) {
  impl_->memory = ObserverMemory();
  impl_->world.reset(mode, rng);
  impl_->observer.begin_episode(impl_->world, impl_->memory);
}

bool BulletEnv::step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  impl_->world.step(action);
  return impl_->world.numerically_ok();
}

void BulletEnv::observe(Eigen::Ref<Eigen::VectorXd> out) {
  impl_->observer.observe(impl_->world, impl_->memory, out);
}

void BulletEnv::read(RobotReading& out) const {
  const World& w = impl_->world;
  const int m = w.robot().num_motors(), f = w.robot().num_feet();
  out.position = w.torso_position();
  out.rpy = w.torso_rpy();
  out.linear_velocity = w.torso_linear_velocity();
  out.q.resize(m);
  out.qd.resize(m);
  out.contacts.resize(f);
  out.torques.resize(m);
  w.motor_positions(out.q);
  w.motor_velocities(out.qd);
  w.foot_contacts(out.contacts);
  w.applied_torques(out.torques);
}

void BulletEnv::link_poses(std::vector<Pose>& out) const { impl_->world.link_poses(out); }

}  // namespace selfmodel
