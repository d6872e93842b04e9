// Collision meshes and PyBullet's loadURDF conventions: hulls per OBJ object, STL ASCII = binary,
// scale, mesh paths (relative, file://, package:// via package_paths and ROS_PACKAGE_PATH), the
// vertex limit, inertia from collision shapes, cylinder hulls and <contact> tags.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "selfmodel/core/error.hpp"
#include "selfmodel/sim/world.hpp"
#include "sim/mesh.hpp"
#include "sim/robot_model_impl.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {
const fs::path kRobots = fs::path(SELFMODEL_TEST_DATA_DIR) / "robots";
const fs::path kMeshes = kRobots / "mesh_pkg" / "meshes";

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("selfmodel_mesh_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(Mesh, ObjGivesOneHullPerObjectWithScale) {
  const auto m = load_mesh_hulls(kMeshes / "two_cubes.obj", {2.0, 1.0, 0.5});
  ASSERT_EQ(m->hulls.size(), 2u);
  EXPECT_TRUE(m->nested);
  for (const auto& h : m->hulls) EXPECT_EQ(h.size(), 24u);  // 6 quads, 4 corners each
  double xmin = 1e9, xmax = -1e9, zmax = 0;
  for (const auto& p : m->hulls[0]) {
    xmin = std::min(xmin, p[0]);
    xmax = std::max(xmax, p[0]);
    zmax = std::max(zmax, p[2]);
  }
  EXPECT_NEAR(xmin, 2 * -0.25, 1e-7);  // left cube, x in [-0.25, -0.05], scaled by 2
  EXPECT_NEAR(xmax, 2 * -0.05, 1e-7);
  EXPECT_NEAR(zmax, 0.5 * 0.1, 1e-7);
}

TEST(Mesh, AsciiAndBinaryStlGiveTheSameSingleHull) {
  const auto a = load_mesh_hulls(kMeshes / "cube_ascii.stl", {1, 1, 1});
  const auto b = load_mesh_hulls(kMeshes / "cube_binary.stl", {1, 1, 1});
  ASSERT_EQ(a->hulls.size(), 1u);
  ASSERT_EQ(b->hulls.size(), 1u);
  EXPECT_FALSE(a->nested);
  ASSERT_EQ(a->hulls[0].size(), 36u);  // 12 triangles
  EXPECT_EQ(a->hulls[0], b->hulls[0]);
}

TEST(Mesh, PathsResolveRelativeFileAndPackage) {
  MeshSearch s;
  s.urdf_dir = kRobots;
  EXPECT_EQ(resolve_mesh_path("mesh_pkg/meshes/a.stl", s), (kRobots / "mesh_pkg/meshes/a.stl").lexically_normal());
  EXPECT_EQ(resolve_mesh_path("file:///abs/a.stl", s), fs::path("/abs/a.stl"));
  EXPECT_THROW(resolve_mesh_path("package://mesh_pkg/meshes/a.stl", s), MeshError);  // no search path
  s.package_paths = {kRobots};  // a directory holding the package
  EXPECT_EQ(resolve_mesh_path("package://mesh_pkg/meshes/a.stl", s), (kRobots / "mesh_pkg/meshes/a.stl").lexically_normal());
  s.package_paths = {kRobots / "mesh_pkg"};  // the package directory itself
  EXPECT_EQ(resolve_mesh_path("package://mesh_pkg/meshes/a.stl", s), (kRobots / "mesh_pkg/meshes/a.stl").lexically_normal());
  try {
    resolve_mesh_path("package://mesh_pkg/../pendulum_cart.urdf", s);
    FAIL() << "a path leaving the package was accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("escapes"), std::string::npos) << e.what();
  }
  // ROS_PACKAGE_PATH entries come after the robot YAML's package_paths.
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + kRobots.string()).c_str(), 1);
  const auto paths = package_search_path({"/first"});
  ::unsetenv("ROS_PACKAGE_PATH");
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[0], fs::path("/first"));
  EXPECT_EQ(paths[2], kRobots);
}

TEST(Mesh, MoreVerticesThanTheLimitIsAClearError) {
  const fs::path d = temp_dir("limit");
  {
    std::ofstream f(d / "big.obj");
    f << "o big\nv 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (std::size_t i = 0; i < kMaxMeshVertices / 3 + 1; ++i) f << "f 1 2 3\n";
  }
  try {
    load_mesh_hulls(d / "big.obj", {1, 1, 1});
    FAIL() << "accepted " << kMaxMeshVertices + 3 << " face corners";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the limit"), std::string::npos) << e.what();
  }
}

TEST(Mesh, MeshRobotLoadsWithCollisionInertiaAndContactTags) {
  auto r = load_robot((kRobots / "mesh_robot.yaml").string());
  const auto& impl = r->impl();
  ASSERT_EQ(r->links().size(), 3u);
  // Body: the link compound's only child (the OBJ's compound, at the identity) gives the inertia,
  // its AABB x 0.5, y 0.2, z 0.2 grown by 0.003 per side (hull margin 0.001, counted twice by
  // Bullet's cached hull AABB, plus the OBJ compound's margin 0.001).
  const double lx = 0.5 + 0.006, ly = 0.2 + 0.006, lz = 0.2 + 0.006, m = 2.0;
  EXPECT_NEAR(r->links()[0].inertia_diagonal[0], m / 12 * (ly * ly + lz * lz), 1e-9);  // float vertices
  EXPECT_NEAR(r->links()[0].inertia_diagonal[1], m / 12 * (lx * lx + lz * lz), 1e-9);
  // Toe: a single sphere at the inertial frame, so PyBullet takes the sphere's own inertia.
  EXPECT_NEAR(r->links()[2].inertia_diagonal[0], 0.4 * 0.05 * 0.03 * 0.03, 1e-15);
  EXPECT_EQ(impl.link_desc[0].shapes[0].kind, ShapeDesc::Kind::kMesh);
  EXPECT_DOUBLE_EQ(impl.link_desc[0].friction, 1.0);  // <contact> over friction.default 0.5
  EXPECT_DOUBLE_EQ(impl.link_desc[1].friction, 0.5);
  const auto& c = impl.link_desc[2].contact;
  EXPECT_TRUE(c.friction_anchor);
  EXPECT_DOUBLE_EQ(*c.stiffness, 30000);
  EXPECT_DOUBLE_EQ(*c.damping, 1000);
  EXPECT_DOUBLE_EQ(*c.spinning_friction, 0.1);
  // It falls onto its toe and body and comes to rest above the floor.
  World w(r);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(1);
  for (int t = 0; t < 200; ++t) w.step(a);
  EXPECT_TRUE(w.numerically_ok());
  EXPECT_GT(w.torso_position()[2], 0.05);
  EXPECT_LT(w.torso_position()[2], 0.5);
  EXPECT_LT(std::abs(w.torso_linear_velocity()[2]), 0.05);
}

TEST(Mesh, CylinderHullOptionBuildsPyBulletsHull) {
  const fs::path d = temp_dir("cylinder");
  fs::copy_file(kRobots / "pendulum_cart.urdf", d / "cart.urdf");
  for (const char* mode : {"exact", "hull"}) {
    std::ofstream(d / (std::string(mode) + ".yaml"))
        << "urdf: cart.urdf\ncylinder: " << mode
        << "\nbase: {position: [0, 0, 0.4]}\nmotors:\n  - {joint: hinge_a, max_torque: 2.0}\n";
    auto r = load_robot((d / (std::string(mode) + ".yaml")).string());
    const auto& s = r->impl().link_desc[2].shapes[0];  // leg_b: a plain <cylinder>
    EXPECT_EQ(s.kind, std::string(mode) == "hull" ? ShapeDesc::Kind::kCylinderHull : ShapeDesc::Kind::kCylinder);
    World w(r);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(1);
    for (int t = 0; t < 100; ++t) w.step(a);
    EXPECT_TRUE(w.numerically_ok()) << mode;
  }
}
