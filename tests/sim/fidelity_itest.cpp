// Fidelity against PyBullet's own trajectories (tests/data/pybullet_trajectories, README
// protocol): zero start, actions A (zeros) and B (0.5 sin(2 pi t / 30 + j)), 100 control steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "selfmodel/sim/world.hpp"
#include "support/reference_trajectory.hpp"

namespace fs = std::filesystem;
using namespace selfmodel;

namespace {

using test_support::Csv;
using test_support::quat_from_rpy;
using test_support::read_csv;
using test_support::rot_angle;

fs::path traj_dir() { return fs::path(SELFMODEL_TEST_DATA_DIR) / "pybullet_trajectories"; }

struct Trajectory {
  std::vector<std::array<double, 3>> pos, vel;
  std::vector<std::array<double, 4>> orn;
  std::vector<Eigen::VectorXd> q, qd, contact;
};

Trajectory replay(const std::string& robot, char seq) {
  auto model = load_robot(robot);
  World w(model);
  Rng rng(0);
  w.reset(ResetMode::kZero, rng);
  const int m = model->num_motors();
  Trajectory r;
  Eigen::VectorXd a(m), q(m), qd(m), c(model->num_feet());
  auto record = [&] {
    r.pos.push_back(w.torso_position());
    r.vel.push_back(w.torso_linear_velocity());
    r.orn.push_back(w.torso_orientation());
    w.motor_positions(q);
    w.motor_velocities(qd);
    w.foot_contacts(c);
    r.q.push_back(q);
    r.qd.push_back(qd);
    r.contact.push_back(c);
  };
  record();
  for (int t = 0; t < 100; ++t) {
    for (int j = 0; j < m; ++j) a[j] = seq == 'A' ? 0.0 : 0.5 * std::sin(2 * M_PI * t / 30.0 + j);
    w.step(a);
    record();
  }
  return r;
}

struct Dev {
  std::vector<double> pos, vel;  // per row
};

Dev compare(const Trajectory& r, const Csv& c, const std::vector<std::string>& motors) {
  Dev d;
  for (std::size_t t = 0; t < c.rows.size(); ++t) {
    const auto& row = c.rows[t];
    double dp = 0, dv = 0;
    for (int k = 0; k < 3; ++k) {
      dp = std::max(dp, std::abs(r.pos[t][k] - row[1 + k]));
      dv = std::max(dv, std::abs(r.vel[t][k] - row[7 + k]));
    }
    dp = std::max(dp, rot_angle(r.orn[t], quat_from_rpy(row[4], row[5], row[6])));
    for (std::size_t j = 0; j < motors.size(); ++j) {
      dp = std::max(dp, std::abs(r.q[t][j] - row[c.col("q_" + motors[j])]));
      dv = std::max(dv, std::abs(r.qd[t][j] - row[c.col("qd_" + motors[j])]));
    }
    d.pos.push_back(dp);
    d.vel.push_back(dv);
  }
  return d;
}

double window_max(const std::vector<double>& v, int a, int b) {
  double m = 0;
  for (int i = a; i <= b && i < static_cast<int>(v.size()); ++i) m = std::max(m, v[i]);
  return m;
}

struct Case {
  std::string robot, file;
  char seq;
  int free_fall_last;            // last row in free fall (A), 0 if none
  std::array<double, 3> tol;     // position-level tolerance for rows 1-10, 11-20, 21-30 (0 = skip)
  bool known_deviation = false;  // the port misses a window tolerance (measured values in docs/robots.md)
};

// gtest prints a parameter with PrintTo if there is one (else as raw bytes in ctest's list).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.file << "_" << c.seq << (c.known_deviation ? " (known deviation)" : "");
}

// Tolerances: README "Suggested tolerances" = max(1e-6, 10 x PyBullet's spread in that window);
// velocities 40x that. Hopper/Walker2D A: pointwise only through step 5 (free fall).
const std::vector<Case> kCases = {
    {"hopper", "Hopper", 'A', 5, {0, 0, 0}},
    {"hopper", "Hopper", 'B', 0, {3e-2, 2e-3, 3e-3}},
    {"walker2d", "Walker2D", 'A', 5, {0, 0, 0}},
    {"walker2d", "Walker2D", 'B', 0, {2e-2, 2e-2, 4e-2}},
    {"half_cheetah", "HalfCheetah", 'A', 7, {5e-5, 4e-5, 3e-4}},
    {"half_cheetah", "HalfCheetah", 'B', 0, {2e-4, 7e-2, 1e-1}},
    {"ant", "Ant", 'A', 19, {1e-5, 2e-5, 2e-5}},
    {"ant", "Ant", 'B', 0, {1e-5, 1e-4, 9e-4}},
    {"humanoid", "Humanoid", 'A', 0, {1e-5, 8e-4, 2e-3}},
    {"humanoid", "Humanoid", 'B', 0, {5e-5, 3e-4, 2e-3}},
};

class Fidelity : public ::testing::TestWithParam<Case> {};

TEST_P(Fidelity, MatchesPyBullet) {
  const Case& cs = GetParam();
  const fs::path file = traj_dir() / (cs.file + "_" + cs.seq + ".csv");
  // The reference files are part of the project (tests/data): a missing one is a failure, not a skip.
  ASSERT_TRUE(fs::exists(file)) << "expected PyBullet's reference trajectory at " << file << ", found no file";
  const Csv c = read_csv(file);
  auto model = load_robot(cs.robot);
  const auto motors = model->motor_names();
  const Trajectory r = replay(cs.robot, cs.seq);
  const Dev d = compare(r, c, motors);

  // Row 0 exact (to print precision, 9 significant digits).
  EXPECT_LE(d.pos[0], 1e-8) << "row 0";
  EXPECT_LE(d.vel[0], 1e-12) << "row 0 velocity";
  // Free fall to 1e-8 m in z and 1e-7 m/s in vz.
  for (int t = 1; t <= cs.free_fall_last; ++t) {
    EXPECT_NEAR(r.pos[t][2], c.rows[t][3], 1e-8) << "free fall z at step " << t;
    EXPECT_NEAR(r.vel[t][2], c.rows[t][9], 1e-7) << "free fall vz at step " << t;
  }
  const int w[3][2] = {{1, 10}, {11, 20}, {21, 30}};
  std::printf("[fidelity] %-12s %c  pos-dev 1-10 %.2e 11-20 %.2e 21-30 %.2e 31-50 %.2e | vel-dev 1-10 %.2e 11-20 %.2e 21-30 %.2e\n",
              cs.robot.c_str(), cs.seq, window_max(d.pos, 1, 10), window_max(d.pos, 11, 20), window_max(d.pos, 21, 30),
              window_max(d.pos, 31, 50), window_max(d.vel, 1, 10), window_max(d.vel, 11, 20), window_max(d.vel, 21, 30));
  std::string misses;
  for (int k = 0; k < 3; ++k) {
    if (cs.tol[k] <= 0) continue;
    const double dp = window_max(d.pos, w[k][0], w[k][1]), dv = window_max(d.vel, w[k][0], w[k][1]);
    char buf[200];
    if (dp > cs.tol[k] || dv > 40 * cs.tol[k]) {
      std::snprintf(buf, sizeof buf, " steps %d-%d: position %.2e (tol %.1e), velocity %.2e (tol %.1e);", w[k][0], w[k][1],
                    dp, cs.tol[k], dv, 40 * cs.tol[k]);
      misses += buf;
    }
    if (!cs.known_deviation) {
      EXPECT_LE(dp, cs.tol[k]) << "position-level deviation, steps " << w[k][0] << "-" << w[k][1];
      EXPECT_LE(dv, 40 * cs.tol[k]) << "velocity deviation, steps " << w[k][0] << "-" << w[k][1];
    }
  }
  // Outcome at step 100: fallen or not (the robot's alive height rule), resting height within 2 cm (A).
  const double z_ref = c.rows[100][3], z = r.pos[100][2];
  const auto& alive = model->alive_rule();
  if (alive.min_z) {
    EXPECT_EQ(z > *alive.min_z, z_ref > *alive.min_z) << "fallen-or-not at step 100, z " << z << " vs " << z_ref;
  }
  if (cs.seq == 'A') {
    if (std::abs(z - z_ref) > 0.02) {
      misses += " resting height at step 100 " + std::to_string(z) + " vs " + std::to_string(z_ref) + " (tol 0.02);";
      if (!cs.known_deviation) ADD_FAILURE() << "resting height at step 100: " << z << " vs " << z_ref;
    }
  }
  std::printf("[fidelity] %-12s %c  z(100) %.6f ref %.6f  x(100) %.4f ref %.4f\n", cs.robot.c_str(), cs.seq, z, z_ref,
              r.pos[100][0], c.rows[100][1]);
  // First foot contact step (where the spread is small): +-1 step.
  const int nf = model->num_feet();
  int first = -1, first_ref = -1;
  for (int t = 0; t <= 100 && (first < 0 || first_ref < 0); ++t) {
    for (int f = 0; f < nf; ++f) {
      if (first < 0 && r.contact[t][f] > 0) first = t;
      if (first_ref < 0 && c.rows[t][c.col("contact_" + model->foot_links()[f])] > 0) first_ref = t;
    }
  }
  EXPECT_LE(std::abs(first - first_ref), 1) << "first foot contact step " << first << " vs " << first_ref;
  if (cs.known_deviation && !misses.empty())
    GTEST_SKIP() << "known deviation from PyBullet beyond the README tolerance (knife-edge landing, "
                    "see docs/robots.md):" << misses;
  if (cs.known_deviation && misses.empty()) ADD_FAILURE() << "marked as a known deviation but now within tolerance: unmark it";
}

INSTANTIATE_TEST_SUITE_P(PyBullet, Fidelity, ::testing::ValuesIn(kCases), [](const auto& info) {
  return info.param.file + "_" + std::string(1, info.param.seq);
});

}  // namespace
