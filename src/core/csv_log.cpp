#include "selfmodel/core/csv_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"

namespace selfmodel {
namespace fs = std::filesystem;

namespace {

// Cells of a single newline-terminated line; throws std::invalid_argument naming `what`.
std::size_t cells_of_line(std::string_view line, const char* what) {
  if (line.empty() || line.back() != '\n' || line.find('\n') != line.size() - 1)
    throw std::invalid_argument(std::string("CsvAppendLog: the ") + what +
                                " must be one line ending in '\\n', got " +
                                std::to_string(std::count(line.begin(), line.end(), '\n')) +
                                " newlines in " + std::to_string(line.size()) + " bytes");
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

}  // namespace

CsvAppendLog::CsvAppendLog(const fs::path& path, std::string_view header)
    : path_(path), text_(header), columns_(cells_of_line(header, "header")) {
  write_atomic(path_, text_);
}

void CsvAppendLog::append(std::string_view row) {
  if (closed_) throw std::logic_error("CsvAppendLog::append on closed '" + path_.string() + "'");
  const std::size_t cells = cells_of_line(row, "row");
  if (cells != columns_)
    throw std::invalid_argument("CsvAppendLog: '" + path_.string() + "' has " +
                                std::to_string(columns_) + " columns, the row has " +
                                std::to_string(cells) + " cells");
  const std::size_t old_size = text_.size();
  text_ += row;
  try {
    write_atomic(path_, text_);  // the old file or the new one, never a part of a row
  } catch (const IoError& e) {
    text_.resize(old_size);
    throw IoError("cannot append row " + std::to_string(rows_ + 1) + ": " + e.what() + "; '" +
                  path_.string() + "' keeps its " + std::to_string(rows_) + " whole rows");
  }
  ++rows_;
}

std::vector<std::string> split_csv_line(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.emplace_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

CsvLog read_csv_log(const fs::path& path) {
  const std::string text = read_file(path);
  CsvLog log;
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    ++line_no;
    if (nl == std::string::npos) {  // the last line has no newline: a torn row
      if (line_no == 1)
        throw FormatError(path.string() + ":1: expected a header line ending in a newline, found " +
                          std::to_string(text.size()) + " bytes without one (an unfinished file)");
      log.torn_tail = text.substr(pos);
      break;
    }
    std::string_view line(text.data() + pos, nl - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = nl + 1;
    std::vector<std::string> cells = split_csv_line(line);
    if (line_no == 1) {
      log.header = std::move(cells);
      continue;
    }
    if (cells.size() != log.header.size())
      throw FormatError(path.string() + ":" + std::to_string(line_no) + ": expected " +
                        std::to_string(log.header.size()) + " comma-separated cells (as the header), found " +
                        std::to_string(cells.size()));
    log.rows.push_back(std::move(cells));
  }
  if (line_no == 0) throw FormatError(path.string() + ": expected a CSV header line, found an empty file");
  return log;
}

double parse_csv_number(const std::string& cell, const std::string& where) {
  const char* begin = cell.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (cell.empty() || end != begin + cell.size() || (errno == ERANGE && std::isinf(v)))
    throw FormatError(where + ": expected a number, found '" + cell + "'");
  return v;
}

}  // namespace selfmodel
