// Laikago (robots/laikago, a mesh robot loaded with PyBullet's loadURDF defaults) against PyBullet's
// own trajectories of it (tests/data/laikago, copied from the reference's robots/laikago with its
// README's protocol and rules): zero start, actions A (zeros) and B (0.5 sin(2 pi t / 30 + j)).
#include <gtest/gtest.h>

#include <iostream>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "selfmodel/sim/world.hpp"
#include "support/reference_trajectory.hpp"

namespace fs = std::filesystem;
using namespace selfmodel;
using namespace selfmodel::test_support;

namespace {

const fs::path kData = fs::path(SELFMODEL_TEST_DATA_DIR) / "laikago";

struct Row {
  double dpos = 0, dvel = 0, z = 0;
  std::vector<double> contact;
};

// Replays the reference's actions file (one row per step, one column per motor) and compares each
// row with the reference: position-level (torso position, orientation angle, joint angles) and
// velocity-level (torso velocity, joint velocities) maximum deviations.
std::vector<Row> replay_and_compare(char seq, const Csv& ref) {
  auto model = load_robot("laikago");
  const Csv actions = read_csv(kData / (std::string("actions_Laikago_") + seq + ".csv"));
  const auto motors = model->motor_names();
  EXPECT_EQ(actions.header, motors) << "the robot YAML's motor order must be the actions file's";
  World w(model);
  Rng rng(0);
  w.reset(ResetMode::kZero, rng);
  const int m = model->num_motors();
  Eigen::VectorXd a(m), q(m), qd(m), c(model->num_feet());
  std::vector<Row> out;
  for (std::size_t t = 0; t < ref.rows.size(); ++t) {
    if (t > 0) {
      for (int j = 0; j < m; ++j) a[j] = actions.rows[t - 1][static_cast<std::size_t>(j)];
      w.step(a);
    }
    const auto& r = ref.rows[t];
    Row row;
    const auto p = w.torso_position(), v = w.torso_linear_velocity();
    for (int k = 0; k < 3; ++k) {
      row.dpos = std::max(row.dpos, std::abs(p[k] - r[1 + k]));
      row.dvel = std::max(row.dvel, std::abs(v[k] - r[7 + k]));
    }
    row.dpos = std::max(row.dpos, rot_angle(w.torso_orientation(), quat_from_rpy(r[4], r[5], r[6])));
    w.motor_positions(q);
    w.motor_velocities(qd);
    for (int j = 0; j < m; ++j) {
      row.dpos = std::max(row.dpos, std::abs(q[j] - r[ref.col("q_" + motors[j])]));
      row.dvel = std::max(row.dvel, std::abs(qd[j] - r[ref.col("qd_" + motors[j])]));
    }
    w.foot_contacts(c);
    row.contact.assign(c.data(), c.data() + c.size());
    row.z = p[2];
    out.push_back(row);
  }
  return out;
}

// Windows where the port is known to miss the README tolerance (measured in docs/robots.md,
// "Laikago"). None since 2026-12-18: the three misses of steps 11-28 (A's FR hip 3.2 rad/s off at
// step 20, as the chassis reached the floor) came from two PyBullet conventions now followed, the
// reference script's unsorted overlapping pairs (collision.deterministic_overlapping_pairs:
// false in the robot YAML) and the AABB of OBJ hulls taken before optimizeConvexHull. A known
// miss is pinned: it is printed and recorded as a test property (the suite reports 0 skipped on
// a fresh clone, and docs/robots.md lists the misses); a known miss that comes within tolerance
// fails the test, so that it gets unmarked. Everything not marked is asserted.
struct KnownMiss {
  char seq;
  int window;     // index into spread.json "windows"
  bool velocity;  // false: position-level
};
const std::vector<KnownMiss> kKnownMisses = {};

bool known_miss(char seq, int window, bool velocity) {
  for (const auto& k : kKnownMisses)
    if (k.seq == seq && k.window == window && k.velocity == velocity) return true;
  return false;
}

class LaikagoFidelity : public ::testing::TestWithParam<char> {};

TEST_P(LaikagoFidelity, MatchesPyBulletWithinItsOwnSpread) {
  const char seq = GetParam();
  const Csv ref = read_csv(kData / (std::string("Laikago_") + seq + ".csv"));
  ASSERT_EQ(ref.rows.size(), 101u);
  nlohmann::json spread;
  std::ifstream(kData / "spread.json") >> spread;
  const auto& s = spread["Laikago"][std::string(1, seq)];
  const int cut = s["cut"].get<int>();
  const auto rows = replay_and_compare(seq, ref);
  std::string misses;

  EXPECT_LE(rows[0].dpos, 1e-8) << "row 0";
  EXPECT_LE(rows[0].dvel, 1e-12) << "row 0 velocity";
  if (seq == 'A') {  // free fall until the toes land at step 8
    for (int t = 1; t <= 7; ++t) EXPECT_LE(rows[static_cast<std::size_t>(t)].dpos, 1e-8) << "free fall, step " << t;
  }
  // Before PyBullet's own spread exceeds 1e-2 (cut): positions within max(1e-6, 10 d) of the window,
  // velocities within 40 times that.
  for (std::size_t k = 0; k < spread["windows"].size(); ++k) {
    const int a = spread["windows"][k][0].get<int>(), b = std::min(spread["windows"][k][1].get<int>(), cut - 1);
    const double tol = std::max(1e-6, 10 * s["d"][k].get<double>());
    double dp = 0, dv = 0;
    for (int t = a; t <= b; ++t) {
      dp = std::max(dp, rows[static_cast<std::size_t>(t)].dpos);
      dv = std::max(dv, rows[static_cast<std::size_t>(t)].dvel);
    }
    if (a > b) continue;
    std::printf("[laikago] %c steps %d-%d: position %.2e (tol %.2e), velocity %.2e (tol %.2e)\n", seq, a, b, dp, tol, dv,
                40 * tol);
    for (const bool velocity : {false, true}) {
      const double dev = velocity ? dv : dp, limit = velocity ? 40 * tol : tol;
      const std::string what = std::string(velocity ? "velocity" : "position-level") + " deviation, steps " +
                               std::to_string(a) + "-" + std::to_string(b);
      if (!known_miss(seq, static_cast<int>(k), velocity)) {
        EXPECT_LE(dev, limit) << what;
      } else if (dev <= limit) {
        ADD_FAILURE() << what << " is marked as a known miss but is now within tolerance: unmark it";
      } else {
        char buf[160];
        std::snprintf(buf, sizeof buf, " %s %.2e (tol %.2e);", what.c_str(), dev, limit);
        misses += buf;
      }
    }
  }
  // B's outcome over the steps PyBullet's own run is followed to print precision (through step
  // 40; it parts at step 41, where PyBullet's own spread under its 1e-6 perturbations is 0.71):
  // the base height and every position-level value within the README's floor 1e-6 at every step,
  // and the same toes touching the ground. Measured 2026-12-24: base height at most 5.0e-10,
  // position level 4.9e-8, contacts identical (docs/robots.md). A's counterpart is the free fall.
  if (seq == 'B') {
    const auto feet = load_robot("laikago")->foot_links();
    double dz = 0, dp = 0;
    int contact_mismatches = 0;
    for (std::size_t t = 1; t <= 40; ++t) {
      dz = std::max(dz, std::abs(rows[t].z - ref.rows[t][3]));
      dp = std::max(dp, rows[t].dpos);
      for (std::size_t f = 0; f < feet.size(); ++f)
        if ((rows[t].contact[f] > 0) != (ref.rows[t][ref.col("contact_" + feet[f])] > 0)) {
          ++contact_mismatches;
          ADD_FAILURE() << feet[f] << " contact at step " << t << ": " << rows[t].contact[f] << " vs PyBullet's "
                        << ref.rows[t][ref.col("contact_" + feet[f])];
        }
    }
    std::printf("[laikago] B steps 1-40: base height %.2e, position level %.2e (tol 1e-6), %d contact mismatches\n",
                dz, dp, contact_mismatches);
    ::testing::Test::RecordProperty("b_steps_1_40_base_height_dev", std::to_string(dz));
    EXPECT_LE(dz, 1e-6) << "base height, steps 1-40";
    EXPECT_LE(dp, 1e-6) << "position-level deviation, steps 1-40";
  }
  // Outcomes at step 100: fallen (chassis below 0.2 m: A folds onto its body at 0.126) or not (B
  // stands at 0.30), resting height within max(0.05, 2 x PyBullet's z spread). "Fallen or not" is
  // an outcome only where PyBullet's own perturbed runs cannot cross the 0.2 m line, i.e. where
  // |z_ref - 0.2| exceeds their z spread at step 100. A: 0.074 against 1.9e-4, checked. B: 0.102
  // against 0.24, so PyBullet's own 1e-6..1e-12 perturbations can end on either side, and the
  // port's do (base height moved by 1e-12..1e-6 m: z(100) 0.12-0.61, two of five below 0.2;
  // docs/robots.md, "laikago"); there only the resting height is compared. (This condition was
  // added on 2026-12-18, after B's z(100) came out at 0.197 with the two conventions of that day.)
  const double z = rows[100].z, z_ref = ref.rows[100][3];
  const double z_spread = s["z_spread_last"].get<double>();
  std::printf("[laikago] %c z(100) %.6f ref %.6f (PyBullet's z spread %.2e)\n", seq, z, z_ref, z_spread);
  if (std::abs(z_ref - 0.2) > z_spread) {
    EXPECT_EQ(z < 0.2, z_ref < 0.2) << "fallen or not at step 100: z " << z << " vs " << z_ref;
  } else {
    std::printf("[laikago] %c fallen-or-not at step 100 not compared: PyBullet's own runs straddle 0.2 m\n", seq);
    ::testing::Test::RecordProperty("fallen_or_not", "undecided by PyBullet's own spread");
  }
  EXPECT_NEAR(z, z_ref, std::max(0.05, 2 * z_spread)) << "resting height at step 100";
  // First contact of each toe, +-1 step, where PyBullet's spread is small (before cut).
  const auto toes = load_robot("laikago")->foot_links();
  for (std::size_t f = 0; f < toes.size(); ++f) {
    int first = -1, first_ref = -1;
    for (std::size_t t = 0; t < rows.size(); ++t) {
      if (first < 0 && rows[t].contact[f] > 0) first = static_cast<int>(t);
      if (first_ref < 0 && ref.rows[t][ref.col("contact_" + toes[f])] > 0) first_ref = static_cast<int>(t);
    }
    if (first_ref >= 0 && first_ref < cut) {
      EXPECT_LE(std::abs(first - first_ref), 1) << toes[f] << " first contact " << first << " vs " << first_ref;
    }
  }
  if (!misses.empty()) {
    std::cout << "known deviation from PyBullet beyond the README tolerance (pinned):" << misses << "\n";
    ::testing::Test::RecordProperty("known_deviation", misses);
  }
}

INSTANTIATE_TEST_SUITE_P(PyBullet, LaikagoFidelity, ::testing::Values('A', 'B'),
                         [](const auto& info) { return std::string(1, info.param); });

}  // namespace
