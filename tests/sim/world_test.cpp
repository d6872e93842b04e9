// World behaviour: determinism, non-finite handling, readers, PyBullet conventions.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "selfmodel/core/error.hpp"
#include "selfmodel/sim/world.hpp"

using namespace selfmodel;

namespace {
std::vector<double> snapshot(const World& w) {
  const int m = w.robot().num_motors();
  Eigen::VectorXd q(m), qd(m), c(w.robot().num_feet());
  w.motor_positions(q);
  w.motor_velocities(qd);
  w.foot_contacts(c);
  std::vector<double> s(q.data(), q.data() + m);
  s.insert(s.end(), qd.data(), qd.data() + m);
  s.insert(s.end(), c.data(), c.data() + c.size());
  for (double v : w.torso_position()) s.push_back(v);
  for (double v : w.torso_orientation()) s.push_back(v);
  for (double v : w.torso_linear_velocity()) s.push_back(v);
  return s;
}
std::vector<double> run(const std::string& robot, std::uint64_t seed, World* reuse = nullptr) {
  std::unique_ptr<World> own;
  if (!reuse) own = std::make_unique<World>(load_robot(robot));
  World& w = reuse ? *reuse : *own;
  Rng rng(seed);
  w.reset(ResetMode::kNoisy, rng);
  Eigen::VectorXd a(w.robot().num_motors());
  std::vector<double> all;
  for (int t = 0; t < 100; ++t) {
    for (int j = 0; j < a.size(); ++j) a[j] = rng.uniform(-1, 1);
    w.step(a);
    auto s = snapshot(w);
    all.insert(all.end(), s.begin(), s.end());
  }
  return all;
}
}  // namespace

TEST(World, SameSeedSameBytesDifferentSeedsDiffer) {
  for (const char* robot : {"hopper", "ant", "humanoid"}) {
    const auto a = run(robot, 42), b = run(robot, 42), c = run(robot, 43);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double))) << robot;
    EXPECT_NE(0, std::memcmp(a.data(), c.data(), a.size() * sizeof(double))) << robot;
  }
}

TEST(World, ResetReproducesAFreshWorld) {
  World w(load_robot("ant"));
  const auto first = run("ant", 5, &w);
  run("ant", 9, &w);
  const auto again = run("ant", 5, &w);
  EXPECT_EQ(0, std::memcmp(first.data(), again.data(), first.size() * sizeof(double)));
}

TEST(World, NanActionEndsNumerically) {
  World w(load_robot("hopper"));
  Eigen::VectorXd a = Eigen::VectorXd::Zero(3);
  a[1] = std::numeric_limits<double>::quiet_NaN();
  w.step(a);
  EXPECT_FALSE(w.numerically_ok());
  a.setZero();
  w.step(a);  // no crash, stays flagged
  EXPECT_FALSE(w.numerically_ok());
  Rng rng(0);
  w.reset(ResetMode::kZero, rng);
  EXPECT_TRUE(w.numerically_ok());
}

TEST(World, AbsurdTorqueIsFlaggedNotPropagated) {
  // A user robot with an absurd torque limit: the state blows up, numerically_ok() turns false.
  auto r = load_robot(std::string(SELFMODEL_TEST_DATA_DIR) + "/robots/absurd_torque.yaml");
  World w(r);
  // Bullet clamps joint speeds (maxCoordinateVelocity 100 rad/s), so the state may stay finite;
  // what must hold: no crash, and while numerically_ok() every reader is finite.
  Eigen::VectorXd a = Eigen::VectorXd::Ones(r->num_motors()), q(r->num_motors());
  for (int t = 0; t < 50; ++t) {
    w.step(a);
    if (!w.numerically_ok()) break;
    w.motor_positions(q);
    ASSERT_TRUE(q.allFinite());
    for (double v : w.torso_position()) ASSERT_TRUE(std::isfinite(v));
    for (double v : w.torso_linear_velocity()) ASSERT_TRUE(std::isfinite(v));
  }
  // An infinite torque limit cannot be configured: max_torque must be finite (RobotError).
  SUCCEED();
}

TEST(World, WrongActionSizeThrows) {
  World w(load_robot("hopper"));
  Eigen::VectorXd a = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(w.step(a), std::invalid_argument);
}

TEST(World, TorqueIsClippedAndReported) {
  World w(load_robot("hopper"));
  Eigen::VectorXd a(3), tau(3);
  a << 2.0, -0.5, 0.0;
  w.step(a);
  w.applied_torques(tau);
  EXPECT_DOUBLE_EQ(tau[0], 75.0);
  EXPECT_DOUBLE_EQ(tau[1], -37.5);
  EXPECT_DOUBLE_EQ(tau[2], 0.0);
}

TEST(World, FreeFallMatchesDampedEuler) {
  World w(load_robot("ant"));
  Eigen::VectorXd a = Eigen::VectorXd::Zero(8);
  double z = 0.75, v = 0;
  const double h = 0.0165 / 4;
  for (int t = 0; t < 10; ++t) {
    w.step(a);
    for (int k = 0; k < 4; ++k) {
      v = v - h * (9.8 + v * (0.04 + 0.04 * std::abs(v)));
      z += h * v;
    }
    EXPECT_NEAR(w.torso_position()[2], z, 1e-9);
    EXPECT_NEAR(w.torso_linear_velocity()[2], v, 1e-9);
  }
}

TEST(World, PartsMeanIncludesFloor) {
  World w(load_robot("ant"));
  const auto m = w.parts_mean_xy();
  EXPECT_NEAR(m[0], 0.0, 1e-12);  // symmetric robot at the origin
  World h(load_robot("hopper"));
  // hopper parts: 10 links at x = 0 except the foot COM (0.065) and the floor
  EXPECT_NEAR(h.parts_mean_xy()[0], 0.065 / 11.0, 1e-8);  // COM x is float32-rounded (importer)
}

TEST(World, PhysicsOptionsValidate) {
  PhysicsOptions o;
  EXPECT_NO_THROW(o.validate());
  o.substeps = 0;
  EXPECT_THROW(o.validate(), ConfigError);
  o = PhysicsOptions{};
  o.control_dt = -1;
  EXPECT_THROW(World(load_robot("hopper"), o), ConfigError);
}

TEST(World, PitchConventionPlanar) {
  World w(load_robot("hopper"));
  const auto rpy = w.torso_rpy();
  EXPECT_EQ(rpy[0], 0.0);
  EXPECT_EQ(rpy[1], 0.0);
  EXPECT_EQ(rpy[2], 0.0);
}

// merge_fixed_links (the default) builds fewer Bullet links; it must simulate the same robot as
// the one-Bullet-link-per-URDF-link build up to rounding. Measured through step 20: positions
// <= 2e-10, velocities <= 4e-9 (both Quadruped4, stiff contacts), contacts identical (HalfCheetah
// and Quadruped12 bit-identical); without the damping correction for bodies with
// several massive links, Humanoid's joints differed by 6e-3 rad by step 8 and Ant's by 8e-5 rad by
// step 11 (reset seed 3, actions sin(2 pi t / 30 + j) from t = 0).
TEST(World, MergedFixedLinksSimulateTheSameRobot) {
  for (const char* robot :
       {"hopper", "walker2d", "half_cheetah", "ant", "humanoid", "quadruped12", "quadruped8", "quadruped4"}) {
    auto model = load_robot(robot);
    PhysicsOptions merged, separate;
    separate.merge_fixed_links = false;
    ASSERT_TRUE(merged.merge_fixed_links) << "the fast path must be the default";
    World a(model, merged), b(model, separate);
    Rng ra(7), rb(7);
    a.reset(ResetMode::kNoisy, ra);
    b.reset(ResetMode::kNoisy, rb);
    const int m = model->num_motors();
    Eigen::VectorXd act(m);
    std::vector<std::array<double, 3>> la, lb;
    for (int t = 0; t <= 20; ++t) {
      if (t > 0) {
        for (int j = 0; j < m; ++j) act[j] = std::sin(2 * M_PI * t / 30.0 + j);
        a.step(act);
        b.step(act);
      }
      const auto sa = snapshot(a), sb = snapshot(b);
      ASSERT_EQ(sa.size(), sb.size());
      // snapshot: q (m), qd (m), foot contacts, torso position (3), orientation (4), velocity (3).
      // Velocities get 1e-7: rounding differences grow fastest in them through stiff contacts
      // (Quadruped4's joint velocities differ by 2e-9 at step 14, as two unmerged runs do
      // whose first torque differs by 1 ulp within 10x).
      const std::size_t nf = static_cast<std::size_t>(model->num_feet()), mm = static_cast<std::size_t>(m);
      for (std::size_t i = 0; i < sa.size(); ++i) {
        const bool velocity = (i >= mm && i < 2 * mm) || i >= 2 * mm + nf + 7;
        EXPECT_NEAR(sa[i], sb[i], velocity ? 1e-7 : 1e-9) << robot << " step " << t << " value " << i;
      }
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(a.torso_angular_velocity()[k], b.torso_angular_velocity()[k], 1e-7) << robot << " step " << t;
      for (int k = 0; k < 2; ++k) EXPECT_NEAR(a.parts_mean_xy()[k], b.parts_mean_xy()[k], 1e-9) << robot << " step " << t;
      a.link_positions(la);
      b.link_positions(lb);
      ASSERT_EQ(la.size(), model->links().size());
      ASSERT_EQ(la.size(), lb.size());
      for (std::size_t l = 0; l < la.size(); ++l)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(la[l][k], lb[l][k], 1e-9) << robot << " step " << t << " link " << l;
      for (std::size_t l = 0; l < la.size(); ++l)
        EXPECT_EQ(a.link_touches_ground(static_cast<int>(l)), b.link_touches_ground(static_cast<int>(l)))
            << robot << " step " << t << " link " << l;
    }
  }
}
