#include "selfmodel/core/csv.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"

namespace selfmodel {

std::optional<int> CsvTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return std::nullopt;
}

int CsvTable::column(const std::string& name) const {
  if (auto c = find(name)) return *c;
  throw ConfigError("table has no column '" + name + "'");
}

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    // Trim blanks and a trailing carriage return (files written on Windows).
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

}  // namespace

CsvTable read_csv_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw FormatError("cannot open CSV file '" + path.string() + "'");
  CsvTable t;
  std::string line;
  int line_no = 0;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto cells = split_csv_line(line);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw FormatError(path.string() + ":" + std::to_string(line_no) + ": expected " +
                        std::to_string(t.columns.size()) + " values (one per header column), found " +
                        std::to_string(cells.size()));
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (!parse_double(cells[c], row[c]))
        throw FormatError(path.string() + ":" + std::to_string(line_no) + ": column " +
                          std::to_string(c + 1) + " ('" + t.columns[c] + "'): expected a number, found '" +
                          cells[c] + "'");
    rows.push_back(std::move(row));
  }
  if (t.columns.empty()) throw FormatError(path.string() + ": expected a header row, found an empty file");
  t.rows.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(t.columns.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      t.rows(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
  return t;
}


void write_csv_table(const std::filesystem::path& path, const CsvTable& table) {
  write_atomic(path, [&](std::ostream& out) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) out << (c ? "," : "") << table.columns[c];
    out << "\n";
    char buf[64];
    for (Eigen::Index r = 0; r < table.rows.rows(); ++r) {
      for (Eigen::Index c = 0; c < table.rows.cols(); ++c) {
        std::snprintf(buf, sizeof buf, "%.9g", table.rows(r, c));
        out << (c ? "," : "") << buf;
      }
      out << "\n";
    }
  });
}

}  // namespace selfmodel
