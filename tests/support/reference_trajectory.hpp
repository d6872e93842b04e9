// PyBullet reference trajectory files (the columns of the reference's pybullet_trajectories
// README): a CSV reader and the orientation comparison the fidelity tests use.
// (tests/sim/fidelity_itest.cpp still has its own copies; switch it over once issue 15's edits of
// that file are merged.)
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace selfmodel::test_support {

/// A CSV file of numbers with a header row.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// Index of column `name`; a missing column fails the test (and gives column 0).
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "column " << name << " not in the reference file";
    return 0;
  }
};

/// Reads a header row and rows of numbers.
inline Csv read_csv(const std::filesystem::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) c.header.push_back(f);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<double> r;
    for (std::string f; std::getline(ls, f, ',');) r.push_back(std::stod(f));
    c.rows.push_back(r);
  }
  return c;
}

/// Quaternion (x, y, z, w) from PyBullet's Euler triple, R = Rz(yaw) Ry(pitch) Rx(roll).
inline std::array<double, 4> quat_from_rpy(double r, double p, double y) {
  const double cr = std::cos(r / 2), sr = std::sin(r / 2), cp = std::cos(p / 2), sp = std::sin(p / 2),
               cy = std::cos(y / 2), sy = std::sin(y / 2);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

/// Rotation angle (rad) between two unit quaternions.
inline double rot_angle(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double d = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * std::acos(std::min(1.0, d));
}

}  // namespace selfmodel::test_support
