// Off-diagonal inertia tensors: the principal frame is proper and PyBullet's (btMatrix3x3::
// diagonalize), and a body whose tensor is written once diagonal in a rotated inertial frame and
// once rotated (off-diagonal terms) in an unrotated one moves identically.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "selfmodel/sim/world.hpp"
#include "sim/robot_model_impl.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {  // URDF: R = Rz(y) Ry(p) Rx(r)
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// An <inertial> with principal moments `d` about axes rotated by `rpy`: either written as is
// (diagonal tensor, rotated origin) or as the rotated tensor R diag(d) R^T with no rotation.
std::string inertial(double mass, const Eigen::Vector3d& d, const Eigen::Vector3d& rpy, bool as_tensor) {
  const Eigen::Matrix3d r = rpy_matrix(rpy);
  const Eigen::Matrix3d t = as_tensor ? Eigen::Matrix3d(r * d.asDiagonal() * r.transpose()) : Eigen::Matrix3d(d.asDiagonal());
  const Eigen::Vector3d o = as_tensor ? Eigen::Vector3d::Zero() : rpy;
  return "<inertial><origin xyz=\"0.01 -0.02 0.005\" rpy=\"" + num(o[0]) + " " + num(o[1]) + " " + num(o[2]) +
         "\"/><mass value=\"" + num(mass) + "\"/><inertia ixx=\"" + num(t(0, 0)) + "\" ixy=\"" + num(t(0, 1)) +
         "\" ixz=\"" + num(t(0, 2)) + "\" iyy=\"" + num(t(1, 1)) + "\" iyz=\"" + num(t(1, 2)) + "\" izz=\"" +
         num(t(2, 2)) + "\"/></inertial>";
}

// A floating box with a two-joint arm; the base's or the arm's inertia is the one under test.
fs::path write_robot(const std::string& tag, bool base_under_test, const Eigen::Vector3d& rpy, bool as_tensor) {
  const fs::path dir = fs::temp_directory_path() / ("selfmodel_inertia_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Eigen::Vector3d base_d(0.03, 0.012, 0.026), arm_d(0.004, 0.0011, 0.0043);
  const std::string base_in = base_under_test ? inertial(2.0, base_d, rpy, as_tensor)
                                              : inertial(2.0, base_d, Eigen::Vector3d::Zero(), false);
  const std::string arm_in =
      base_under_test ? inertial(0.4, arm_d, Eigen::Vector3d::Zero(), false) : inertial(0.4, arm_d, rpy, as_tensor);
  const std::string urdf =
      "<robot name=\"r\">"
      "<link name=\"body\">" + base_in +
      "<collision><geometry><box size=\"0.3 0.2 0.1\"/></geometry></collision></link>"
      "<link name=\"arm\">" + arm_in +
      "<collision><origin xyz=\"0 0 -0.1\"/><geometry><box size=\"0.04 0.04 0.2\"/></geometry></collision></link>"
      "<link name=\"hand\"><inertial><origin xyz=\"0 0 -0.05\"/><mass value=\"0.1\"/>"
      "<inertia ixx=\"0.0002\" ixy=\"0\" ixz=\"0\" iyy=\"0.0003\" iyz=\"0\" izz=\"0.0001\"/></inertial>"
      "<collision><geometry><sphere radius=\"0.03\"/></geometry></collision></link>"
      "<joint name=\"j1\" type=\"continuous\"><parent link=\"body\"/><child link=\"arm\"/>"
      "<origin xyz=\"0.1 0.05 -0.05\"/><axis xyz=\"0.3 1 0.2\"/></joint>"
      "<joint name=\"j2\" type=\"continuous\"><parent link=\"arm\"/><child link=\"hand\"/>"
      "<origin xyz=\"0 0 -0.2\"/><axis xyz=\"1 0 0\"/></joint>"
      "</robot>";
  const fs::path u = dir / (tag + ".urdf"), y = dir / (tag + ".yaml");
  std::ofstream(u) << urdf;
  std::ofstream(y) << "urdf: " << u.filename().string()
                   << "\nmotors:\n  - {joint: j1, max_torque: 1.0}\n  - {joint: j2, max_torque: 0.5}\n"
                      "base: {position: [0, 0, 2.5], rpy: [0.1, -0.2, 0.3]}\n";
  return y;
}

// Every link's COM, the torso state and the joints over 40 control steps of sine torques, in
// the air (contacts would add round-off chaos: the collision frames differ by the rotation).
std::vector<double> trajectory(const fs::path& yaml) {
  World w(load_robot(yaml.string()));
  Eigen::VectorXd a(2), q(2), qd(2);
  std::vector<std::array<double, 3>> p;
  std::vector<double> out;
  for (int t = 0; t < 40; ++t) {
    a << std::sin(0.3 * t), std::cos(0.2 * t + 1);
    w.step(a);
    w.link_positions(p);
    for (const auto& x : p) out.insert(out.end(), x.begin(), x.end());
    w.motor_positions(q);
    w.motor_velocities(qd);
    out.insert(out.end(), q.data(), q.data() + 2);
    out.insert(out.end(), qd.data(), qd.data() + 2);
    for (double v : w.torso_position()) out.push_back(v);
    for (double v : w.torso_rpy()) out.push_back(v);
    for (double v : w.torso_linear_velocity()) out.push_back(v);
  }
  return out;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

TEST(Inertia, PrincipalFrameIsAProperRotationThatDiagonalisesTheTensor) {
  const Eigen::Vector3d d(0.03, 0.012, 0.026);
  for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(0.02, -0.03, 0.01), Eigen::Vector3d(0.7, -0.4, 1.1),
                                    Eigen::Vector3d(2.5, 1.2, -2.0)}) {
    const Eigen::Matrix3d r0 = rpy_matrix(rpy);
    const Eigen::Matrix3d tensor = r0 * d.asDiagonal() * r0.transpose();
    const PrincipalAxes pa = principal_axes(tensor);
    EXPECT_NEAR(pa.rotation.determinant(), 1.0, 1e-12) << rpy.transpose();
    EXPECT_LT((pa.rotation.transpose() * pa.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    const Eigen::Matrix3d back = pa.rotation * pa.moments.asDiagonal() * pa.rotation.transpose();
    EXPECT_LT((back - tensor).norm(), 1e-9 * tensor.norm()) << rpy.transpose();
    Eigen::Vector3d sorted = pa.moments, want = d;
    std::sort(sorted.data(), sorted.data() + 3);
    std::sort(want.data(), want.data() + 3);
    EXPECT_LT((sorted - want).norm(), 1e-9 * d.norm());
  }
}

TEST(Inertia, NearlyDiagonalTensorKeepsTheFileAxesAsPyBulletDoes) {
  // Jacobi rotations (btMatrix3x3::diagonalize) start from the file's axes: for small
  // off-diagonal terms the principal frame is the small rotation that produced them, in the
  // file's axis order (here not ascending, so a sorted eigen-decomposition would permute axes).
  const Eigen::Vector3d d(0.03, 0.012, 0.026), rpy(0.02, -0.03, 0.01);
  const Eigen::Matrix3d r0 = rpy_matrix(rpy);
  const PrincipalAxes pa = principal_axes(r0 * d.asDiagonal() * r0.transpose());
  EXPECT_LT((pa.rotation - r0).norm(), 1e-8);
  EXPECT_LT((pa.moments - d).norm(), 1e-12);
  // ...and load_robot puts exactly that frame into the link's inertial frame.
  auto robot = load_robot(write_robot("frame", true, rpy, true).string());
  const auto& q = robot->impl().link_desc[0].inertial_quat;
  const Eigen::Matrix3d loaded = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
  EXPECT_LT((loaded - r0).norm(), 1e-8);
  EXPECT_NEAR(loaded.determinant(), 1.0, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(robot->links()[0].inertia_diagonal[static_cast<std::size_t>(i)], d[i], 1e-12);
}

TEST(Inertia, RotatedTensorMovesAsTheDiagonalOneInARotatedFrame) {
  // Arm link: any rotation (the principal frame of a non-base link is not observable).
  for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(0.7, -0.4, 1.1), Eigen::Vector3d(2.5, 1.2, -2.0)}) {
    const auto a = trajectory(write_robot("arm_diag", false, rpy, false));
    const auto b = trajectory(write_robot("arm_tensor", false, rpy, true));
    ASSERT_EQ(a.size(), b.size());
    EXPECT_LT(max_abs_diff(a, b), 1e-8) << "arm inertia rotated by rpy " << rpy.transpose();
  }
  // Base link: its inertial frame is placed by `base`, so the principal frame is observable;
  // PyBullet's is the small rotation itself (see above), and so must ours be.
  const Eigen::Vector3d rpy(0.02, -0.03, 0.01);
  const auto a = trajectory(write_robot("base_diag", true, rpy, false));
  const auto b = trajectory(write_robot("base_tensor", true, rpy, true));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LT(max_abs_diff(a, b), 1e-6) << "base inertia rotated by rpy " << rpy.transpose();
  // The two really differ from a robot whose base tensor lost its off-diagonal terms.
  const auto c = trajectory(write_robot("base_plain", true, Eigen::Vector3d::Zero(), false));
  EXPECT_GT(max_abs_diff(a, c), 1e-3);
}
