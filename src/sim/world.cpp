// One robot on a ground plane in a Bullet btMultiBodyDynamicsWorld, set up as PyBullet does
// (pybullet_envs' physics settings): see docs/robots.md for the conventions.
// The robot's bodies, colliders and limits are built by stages in world_bodies.cpp,
// world_collision.cpp and world_limits.cpp (see sim/world_impl.hpp); this file keeps the
// world's set-up, step, reset and the readers.
#include "selfmodel/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "selfmodel/core/error.hpp"
#include "sim/shapes.hpp"
#include "sim/world_impl.hpp"

namespace selfmodel {

using namespace world_detail;  // the Bullet subclasses of world_impl.hpp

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

constexpr double kBlowUp = 1e8;  // any state magnitude beyond this is treated as a blow-up

}  // namespace

void World::Impl::build() {
  model = &robot->impl();
  // PyBullet sets this process-wide too. Worlds are built concurrently by BulletVecEnv's
  // workers: write it once (a thread-safe static), not on every build (ThreadSanitizer
  // reported the repeated writes as a data race).
  static const bool dbvt_margin_set = (gDbvtMargin = btScalar(0), true);
  (void)dbvt_margin_set;
  install_hull_plane_algorithm(dispatcher, collision_config, hull_plane_cf, plane_hull_cf);
  install_ground_compound_algorithm(dispatcher, collision_config, ground_compound_cf, ground_hull_cf, hull_ground_cf);
  install_compound_plane_algorithm(dispatcher, collision_config, compound_plane_cf, plane_compound_cf);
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
  // pybullet_envs' setPhysicsEngineParameter(deterministicOverlappingPairs=1): the overlapping pairs
  // are processed sorted by proxy id and the island manifolds sorted by (island, body ids). A robot
  // YAML can turn it off (collision.deterministic_overlapping_pairs: false) for a reference made in
  // a plain PyBullet client, which keeps Bullet's default (off): pairs in the pair cache's order,
  // manifolds sorted by island only (docs/robots.md, "laikago").
  world->getDispatchInfo().m_deterministicOverlappingPairs = model->deterministic_overlapping_pairs;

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

  // The robot, in PyBullet's creation order: the self-collision table the merging needs, the
  // bodies and their btMultiBody, one collider per link with shapes, then the joint limits.
  build_collision_filter();
  const std::vector<int> body_root = build_bodies();
  build_colliders(body_root);
  build_limits();

  const int n = static_cast<int>(model->links.size()) - 1;
  const int nb = mb->getNumLinks();
  const auto& joints = model->joints;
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
  build_actuators();  // after the limits: torque-only robots keep PyBullet's constraint order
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
  for (auto& c : I.actuators) I.world->removeMultiBodyConstraint(c.get());
  for (auto& c : I.colliders) I.world->removeCollisionObject(c.get());
  if (I.mb) I.world->removeMultiBody(I.mb.get());
  I.world->removeCollisionObject(&I.ground);
  I.limits.clear();
  I.actuators.clear();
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
  for (auto& a : I.actuators) a->clear();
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
    const auto mi = static_cast<std::size_t>(i);
    if (const int a = I.actuator_of[mi]; a >= 0) {  // a constraint applies it, substep by substep
      I.actuators[static_cast<std::size_t>(a)]->begin_step(action[i]);
      continue;
    }
    const double tau = I.model->motors[mi].max_torque * std::clamp(action[i], -1.0, 1.0);
    I.last_torque[i] = tau;
    I.mb->addJointTorque(I.motor_link[mi], tau);
  }
  for (auto& d : I.damped) d.force = d.torque = btVector3(0, 0, 0);  // stepSimulation cleared them
  const double h = I.options.control_dt / I.options.substeps;
  I.world->stepSimulation(I.options.control_dt, I.options.substeps, h);
  for (Eigen::Index i = 0; i < nm; ++i)
    if (const int a = I.actuator_of[static_cast<std::size_t>(i)]; a >= 0)
      I.last_torque[i] = I.actuators[static_cast<std::size_t>(a)]->end_step(h);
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

void World::link_poses(std::vector<Pose>& out) const {
  const auto& I = *impl_;
  out.resize(I.com_world.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const LinkDesc& d = I.model->link_desc[k];
    const btTransform com(I.world_to_local[k].inverse(), I.com_world[k]);
    const btTransform link = com * btTransform(bq(d.inertial_quat), bv(d.inertial_xyz)).inverse();
    const btVector3& p = link.getOrigin();
    const btQuaternion q = link.getRotation();
    out[k] = {{p.x(), p.y(), p.z()}, {q.x(), q.y(), q.z(), q.w()}};
  }
}

}  // namespace selfmodel
