#pragma once
/// @file
/// Numeric CSV tables: a header row of column names, then one row of numbers per line
/// (trajectories, action sequences, the PyBullet reference runs). The one CSV reader of the
/// library; experiment/replay.hpp and the fidelity tests read through it.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace selfmodel {

/// A table of numbers with named columns.
struct CsvTable {
  std::vector<std::string> columns;  ///< header, in file order
  Eigen::MatrixXd rows;              ///< (num_rows × columns.size())
  /// Index of column `name`, or nullopt if the table has none.
  std::optional<int> find(const std::string& name) const;
  /// Index of column `name`; throws ConfigError naming it if absent.
  int column(const std::string& name) const;
};

/// Reads a numeric CSV: the first non-blank line is the header; cells are trimmed of blanks and a
/// trailing carriage return; blank lines are skipped. Throws FormatError naming the file and line
/// of the first problem (cannot open, no header, a row with another number of cells than the
/// header, a cell that is not a number or overflows a double).
CsvTable read_csv_table(const std::filesystem::path& path);

/// Writes `table` as CSV (header, then rows with 9 significant digits, "%.9g"), atomically
/// (write_atomic). Throws IoError naming the path on failure.
void write_csv_table(const std::filesystem::path& path, const CsvTable& table);

}  // namespace selfmodel
