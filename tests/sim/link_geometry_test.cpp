// Link world poses, forward kinematics and the drawable link shapes (sim/link_geometry.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "selfmodel/core/error.hpp"
#include "selfmodel/sim/link_geometry.hpp"
#include "selfmodel/sim/world.hpp"

using namespace selfmodel;

namespace {

Eigen::Vector3d transform_point(const Pose& p, const std::array<double, 3>& x) {
  const Eigen::Quaterniond q(p.orientation[3], p.orientation[0], p.orientation[1], p.orientation[2]);
  return q * Eigen::Vector3d(x[0], x[1], x[2]) + Eigen::Vector3d(p.position[0], p.position[1], p.position[2]);
}

// True if link l is the torso or below it (forward kinematics places those from the torso).
bool below_torso(const RobotModel& r, int l) {
  for (; l >= 0; l = r.links()[static_cast<std::size_t>(l)].parent)
    if (l == r.torso_link_index()) return true;
  return false;
}

void expect_fk_matches_world(const std::string& name) {
  World w(load_robot(name));
  Rng rng(7);
  w.reset(ResetMode::kNoisy, rng);
  const RobotModel& r = w.robot();
  Eigen::VectorXd a(r.num_motors()), q(r.num_motors());
  std::vector<Pose> world, fk;
  std::vector<std::array<double, 3>> com;
  int compared = 0;
  for (int t = 0; t < 40; ++t) {
    for (int j = 0; j < a.size(); ++j) a[j] = rng.uniform(-1, 1);
    w.step(a);
    w.link_poses(world);
    w.link_positions(com);
    w.motor_positions(q);
    forward_kinematics(r, {w.torso_position(), w.torso_orientation()}, q, fk);
    ASSERT_EQ(world.size(), r.links().size());
    ASSERT_EQ(fk.size(), r.links().size());
    for (std::size_t l = 0; l < world.size(); ++l) {
      // The link frame carries the link's centre of mass where the World has it.
      const Eigen::Vector3d c = transform_point(world[l], r.links()[l].com);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], com[l][static_cast<std::size_t>(k)], 1e-9) << name << " link " << l;
      if (!below_torso(r, static_cast<int>(l))) continue;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(fk[l].position[static_cast<std::size_t>(k)], world[l].position[static_cast<std::size_t>(k)], 1e-9);
      const Eigen::Quaterniond qa(fk[l].orientation[3], fk[l].orientation[0], fk[l].orientation[1], fk[l].orientation[2]);
      const Eigen::Quaterniond qb(world[l].orientation[3], world[l].orientation[0], world[l].orientation[1], world[l].orientation[2]);
      EXPECT_LT(qa.angularDistance(qb), 1e-9) << name << " link " << l << " step " << t;
      ++compared;
    }
  }
  EXPECT_GT(compared, 40);
}

}  // namespace

TEST(LinkGeometry, ForwardKinematicsEqualsTheWorldsLinkPosesHopper) { expect_fk_matches_world("hopper"); }
TEST(LinkGeometry, ForwardKinematicsEqualsTheWorldsLinkPosesAnt) { expect_fk_matches_world("ant"); }
TEST(LinkGeometry, ForwardKinematicsEqualsTheWorldsLinkPosesHumanoid) { expect_fk_matches_world("humanoid"); }

TEST(LinkGeometry, ForwardKinematicsRejectsAWrongJointCount) {
  auto r = load_robot("ant");
  std::vector<Pose> out;
  try {
    forward_kinematics(*r, Pose{}, Eigen::VectorXd::Zero(3), out);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 8"), std::string::npos) << e.what();
  }
}

TEST(LinkGeometry, ShapesOfTheShippedRobotsAndAMeshRobot) {
  auto ant = load_robot("ant");
  const auto shapes = link_shapes(*ant);
  ASSERT_EQ(shapes.size(), ant->links().size());
  int n = 0;
  for (const auto& l : shapes)
    for (const LinkShape& s : l) {
      ++n;
      EXPECT_GT(s.radius, 0.0);
      EXPECT_TRUE(s.kind == LinkShape::Kind::kSphere || s.kind == LinkShape::Kind::kCapsule);
    }
  EXPECT_GE(n, 9);  // torso sphere + 8 leg capsules at least
  auto mesh = load_robot(std::string(SELFMODEL_TEST_DATA_DIR) + "/robots/mesh_robot.yaml");
  int meshes = 0;
  for (const auto& l : link_shapes(*mesh))
    for (const LinkShape& s : l) {
      if (s.kind != LinkShape::Kind::kMesh) continue;
      ++meshes;
      ASSERT_GE(s.vertices.size(), 4u);
      ASSERT_GE(s.triangles.size(), 4u);
      for (const auto& t : s.triangles)
        for (int i : t) {
          EXPECT_GE(i, 0);
          EXPECT_LT(i, static_cast<int>(s.vertices.size()));
        }
      // A closed hull: Euler's formula for a triangulated convex polyhedron, F = 2V - 4.
      EXPECT_EQ(s.triangles.size(), 2 * s.vertices.size() - 4);
    }
  EXPECT_GE(meshes, 1);
}

TEST(LinkGeometry, QuaternionFromRpyIsPyBulletsConvention) {
  const auto q = quaternion_from_rpy(0.0, 0.0, M_PI / 2);  // yaw 90 degrees about z
  EXPECT_NEAR(q[2], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-15);
  const auto p = quaternion_from_rpy(0.3, 0.0, 0.0);
  EXPECT_NEAR(p[0], std::sin(0.15), 1e-15);
}
