// Shipped robots load with PyBullet's structure (motors, feet, masses); user robots load from a path.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>

#include "selfmodel/core/error.hpp"
#include "selfmodel/sim/world.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

struct Expect {
  std::string name;
  int motors, feet;
  double mass;
  bool fixed;
};
// Readable parameter in gtest/ctest output (instead of raw bytes).
void PrintTo(const Expect& e, std::ostream* os) { *os << e.name; }

class ShippedRobot : public ::testing::TestWithParam<Expect> {};

TEST_P(ShippedRobot, LoadsWithSpecStructure) {
  const auto& e = GetParam();
  auto r = load_robot(e.name);
  EXPECT_EQ(r->name(), e.name);
  EXPECT_EQ(r->num_motors(), e.motors);
  EXPECT_EQ(r->num_feet(), e.feet);
  EXPECT_NEAR(r->total_mass(), e.mass, 0.006);
  EXPECT_EQ(r->fixed_base(), e.fixed);
  for (const auto& m : r->motors()) EXPECT_GT(m.max_torque, 0);
  // 200 random steps, noisy reset: finite state throughout.
  World w(r);
  Rng rng(7);
  w.reset(ResetMode::kNoisy, rng);
  Eigen::VectorXd a(r->num_motors());
  for (int t = 0; t < 200; ++t) {
    for (int j = 0; j < a.size(); ++j) a[j] = rng.uniform(-1, 1);
    w.step(a);
    ASSERT_TRUE(w.numerically_ok()) << "step " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Spec, ShippedRobot,
                         ::testing::Values(Expect{"hopper", 3, 1, 15.82, true}, Expect{"walker2d", 6, 2, 23.68, true},
                                           Expect{"half_cheetah", 6, 6, 38.19, true}, Expect{"ant", 8, 4, 182.18, false},
                                           Expect{"humanoid", 17, 2, 42.12, false},
                                           Expect{"quadruped12", 12, 4, 1.48, false},
                                           Expect{"quadruped8", 8, 4, 1.48, false}, Expect{"quadruped4", 4, 4, 1.48, false}),
                         [](const auto& i) { return i.param.name; });

TEST(Robots, ShippedNamesAllLoad) {
  for (const auto& n : shipped_robot_names()) EXPECT_NO_THROW(load_robot(n)) << n;
}

TEST(Robots, ShippedNamesAreEveryRobotYamlInDofOrder) {
  std::set<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(SELFMODEL_SOURCE_DIR) / "configs/robots"))
    if (e.path().extension() == ".yaml") files.insert(e.path().stem().string());
  const std::vector<std::string> names = shipped_robot_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), files);
  EXPECT_EQ(names.size(), files.size());
  for (std::size_t i = 1; i < names.size(); ++i) {
    const int a = load_robot(names[i - 1])->num_motors(), b = load_robot(names[i])->num_motors();
    EXPECT_TRUE(a < b || (a == b && names[i - 1] < names[i])) << names[i - 1] << " (" << a << ") before " << names[i] << " (" << b << ")";
  }
  EXPECT_EQ(shipped_robot_file("hopper"), std::filesystem::path(SELFMODEL_SOURCE_DIR) / "configs/robots/hopper.yaml");
  EXPECT_FALSE(shipped_robot_file("nobot").has_value());
  EXPECT_FALSE(shipped_robot_file("../configs/robots/hopper").has_value());
}

TEST(Robots, SpecJointOrderAndAxes) {
  auto ant = load_robot("ant");
  const std::vector<std::string> order = {"hip_1", "ankle_1", "hip_2", "ankle_2", "hip_3", "ankle_3", "hip_4", "ankle_4"};
  EXPECT_EQ(ant->motor_names(), order);
  const auto& ankle1 = ant->joints()[ant->motors()[1].joint_index];
  EXPECT_DOUBLE_EQ(ankle1.axis[0], -1.0);  // not normalised
  EXPECT_DOUBLE_EQ(ankle1.axis[1], 1.0);
  EXPECT_NEAR(ankle1.lower, 0.5236, 1e-4);
  auto cheetah = load_robot("half_cheetah");
  EXPECT_EQ(cheetah->foot_links(), (std::vector<std::string>{"ffoot", "fshin", "fthigh", "bfoot", "bshin", "bthigh"}));
  EXPECT_EQ(cheetah->links().size(), 17u);  // world base + 16 parts, as PyBullet's robot.parts
}

TEST(Robots, UnknownNameListsShippedRobots) {
  try {
    load_robot("octopus");
    FAIL();
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("hopper"), std::string::npos);
  }
}

TEST(Robots, UserRobotFromYamlPath) {
  auto r = load_robot(std::string(SELFMODEL_TEST_DATA_DIR) + "/robots/pendulum_cart.yaml");
  EXPECT_EQ(r->name(), "pendulum_cart");
  EXPECT_EQ(r->num_motors(), 2);
  EXPECT_EQ(r->num_feet(), 2);
  EXPECT_FALSE(r->fixed_base());
  EXPECT_NEAR(r->base_position()[2], 0.4, 1e-12);
  World w(r);
  Eigen::VectorXd a = Eigen::VectorXd::Constant(2, 0.3), c(2);
  for (int t = 0; t < 100; ++t) w.step(a);
  EXPECT_TRUE(w.numerically_ok());
  w.foot_contacts(c);
  EXPECT_LT(w.torso_position()[2], 0.4);  // it fell onto the floor
}

TEST(Robots, UserRobotFromBareUrdf) {
  auto r = load_robot(std::string(SELFMODEL_TEST_DATA_DIR) + "/robots/pendulum_cart.urdf");
  EXPECT_EQ(r->num_motors(), 2);  // every movable joint, max torque 1
  EXPECT_EQ(r->num_feet(), 0);
  EXPECT_DOUBLE_EQ(r->motors()[0].max_torque, 1.0);
  EXPECT_TRUE(r->yaml_path().empty());
  World w(r);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(2);
  w.step(a);
  EXPECT_TRUE(w.numerically_ok());
}

TEST(Robots, LockedJointsAreFixed) {
  auto q8 = load_robot("quadruped8");
  for (const auto& j : q8->joints())
    if (j.name.find("abduction") != std::string::npos) {
      EXPECT_EQ(j.type, JointType::kFixed) << j.name;
    }
  auto q4 = load_robot("quadruped4");
  EXPECT_EQ(q4->num_motors(), 4);
  World w(q4);
  Rng rng(1);
  w.reset(ResetMode::kZero, rng);
  std::vector<std::array<double, 3>> p;
  w.link_positions(p);
  // the knee is locked at -0.6 rad: the shin COM is displaced in x from the thigh's
  const auto& links = q4->links();
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == "fl_shin") {
      EXPECT_GT(std::abs(p[i][0] - 0.10), 0.02);
    }
}
