// PyBullet reference trajectory files (the columns of the reference's pybullet_trajectories
// README), read with the library's CSV reader (core/csv.hpp), and the orientation comparison the
// fidelity tests use.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "selfmodel/core/csv.hpp"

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

/// Reads a header row and rows of numbers (selfmodel::read_csv_table; a malformed file throws).
inline Csv read_csv(const std::filesystem::path& p) {
  const CsvTable t = read_csv_table(p);
  Csv c;
  c.header = t.columns;
  for (Eigen::Index r = 0; r < t.rows.rows(); ++r) {
    std::vector<double> row(static_cast<std::size_t>(t.rows.cols()));
    for (Eigen::Index k = 0; k < t.rows.cols(); ++k) row[static_cast<std::size_t>(k)] = t.rows(r, k);
    c.rows.push_back(std::move(row));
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
