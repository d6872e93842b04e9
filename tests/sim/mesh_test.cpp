// Collision meshes and PyBullet's loadURDF conventions: hulls per OBJ object, STL ASCII = binary,
// scale, mesh paths (relative, file://, package:// via package_paths and ROS_PACKAGE_PATH), the
// vertex limit, inertia from collision shapes, cylinder hulls and <contact> tags.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <vector>
#include <string>

#include "selfmodel/core/error.hpp"
#include "selfmodel/sim/world.hpp"
#include "sim/mesh.hpp"
#include "sim/shapes.hpp"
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

// PyBullet's OBJ path (createConvexHullFromShapes) caches a hull's AABB from the file's points
// before optimizeConvexHull, whose vertices are snapped to a grid of 1/10216 of the extent; its
// STL path caches it after. Laikago's upper leg (OBJ, 9 hulls) and lower leg (STL) show both.
TEST(Mesh, HullBoxesAreCachedAsPyBulletCachesThem) {
  auto r = load_robot("laikago");
  const auto& desc = r->impl().link_desc;
  auto box_of = [](const std::vector<btVector3>& pts, btVector3& lo, btVector3& hi) {
    lo = btVector3(1e30, 1e30, 1e30);
    hi = -lo;
    for (const auto& p : pts) {
      lo.setMin(p);
      hi.setMax(p);
    }
  };
  auto hull_points = [](const btConvexHullShape& h) {
    return std::vector<btVector3>(h.getUnscaledPoints(), h.getUnscaledPoints() + h.getNumPoints());
  };
  const double m2 = 2 * 0.001;  // the margin, counted by the cached box and again by getAabb
  for (const int link : {2, 3}) {  // FR_upper_leg (OBJ), FR_lower_leg (STL)
    ASSERT_EQ(desc[static_cast<std::size_t>(link)].shapes.size(), 1u);
    const auto& mesh = *desc[static_cast<std::size_t>(link)].shapes[0].mesh;
    std::vector<std::unique_ptr<btCollisionShape>> owned;
    auto compound = build_link_compound(desc[static_cast<std::size_t>(link)], owned);
    std::vector<const btConvexHullShape*> hulls;
    const btCollisionShape* child = compound->getChildShape(0);
    if (mesh.nested) {
      const auto* inner = static_cast<const btCompoundShape*>(child);
      for (int k = 0; k < inner->getNumChildShapes(); ++k)
        hulls.push_back(static_cast<const btConvexHullShape*>(inner->getChildShape(k)));
    } else {
      hulls.push_back(static_cast<const btConvexHullShape*>(child));
    }
    ASSERT_EQ(hulls.size(), mesh.hulls.size());
    double snapped = 0;  // how far the optimized vertices' box is from the file points' box
    for (std::size_t k = 0; k < hulls.size(); ++k) {
      std::vector<btVector3> file_points;
      for (const auto& p : mesh.hulls[k]) file_points.emplace_back(p[0], p[1], p[2]);
      btVector3 flo, fhi, olo, ohi, lo, hi;
      box_of(file_points, flo, fhi);
      box_of(hull_points(*hulls[k]), olo, ohi);
      hulls[k]->getAabb(btTransform::getIdentity(), lo, hi);
      const btVector3 want_lo = mesh.nested ? flo : olo, want_hi = mesh.nested ? fhi : ohi;
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(lo[i], want_lo[i] - m2, 1e-12) << "link " << link << " hull " << k << " axis " << i;
        EXPECT_NEAR(hi[i], want_hi[i] + m2, 1e-12) << "link " << link << " hull " << k << " axis " << i;
        snapped = std::max({snapped, std::abs(olo[i] - flo[i]), std::abs(ohi[i] - fhi[i])});
      }
    }
    if (mesh.nested) {
      EXPECT_GT(snapped, 1e-7) << "the OBJ case must be one where the two boxes differ";
    }
  }
}

// collision.deterministic_overlapping_pairs reaches the world: Laikago's YAML turns it off (the
// reference script's default); with it on, the four toes landing together at step 8 are
// solved in another order and the joint velocities differ.
TEST(Mesh, DeterministicOverlappingPairsOptionReachesTheWorld) {
  const fs::path d = temp_dir("pairs");
  const fs::path src = fs::path(SELFMODEL_SOURCE_DIR) / "configs" / "robots" / "laikago.yaml";
  std::ifstream in(src);
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string rel = "../../robots/laikago/laikago_toes_zup.urdf";
  const auto at = yaml.find(rel);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, rel.size(), (src.parent_path() / rel).lexically_normal().string());
  const std::string off = "deterministic_overlapping_pairs: false";
  const auto k = yaml.find(off);
  ASSERT_NE(k, std::string::npos);
  std::string on = yaml;
  on.replace(k, off.size(), "deterministic_overlapping_pairs: true");
  std::ofstream(d / "off.yaml") << yaml;
  std::ofstream(d / "on.yaml") << on;
  auto r_off = load_robot((d / "off.yaml").string());
  auto r_on = load_robot((d / "on.yaml").string());
  EXPECT_FALSE(r_off->impl().deterministic_overlapping_pairs);
  EXPECT_TRUE(r_on->impl().deterministic_overlapping_pairs);
  EXPECT_TRUE(load_robot("quadruped12")->impl().deterministic_overlapping_pairs);  // the default
  World w_off(r_off), w_on(r_on);
  const int m = r_off->num_motors();
  Eigen::VectorXd a = Eigen::VectorXd::Zero(m), q_off(m), q_on(m);
  for (int t = 0; t < 9; ++t) {
    w_off.step(a);
    w_on.step(a);
  }
  w_off.motor_velocities(q_off);
  w_on.motor_velocities(q_on);
  EXPECT_GT((q_off - q_on).cwiseAbs().maxCoeff(), 1e-6);
}
