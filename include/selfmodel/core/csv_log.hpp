#pragma once
/// @file
/// Growing CSV logs (ppo.csv, dyna.csv: one row per PPO update or evaluation) whose rows reach
/// the file whole, and the matching strict reader.
///
/// Writer (CsvAppendLog): keeps the file's text (header and rows) in memory and, at every
/// append, replaces the file by write_atomic (temporary file, fsync, rename). The file is
/// therefore at every moment the header plus whole rows, whatever kills the process (SIGKILL,
/// power loss) and whenever a reader looks. Why not append each row with one write(2) on an
/// O_APPEND descriptor: that was tried, and tests/core/csv_log_test.cpp's kill test found torn
/// rows (the kernel checks for a fatal signal between the pages of one write, so a SIGKILL tears
/// a row that spans a 4 KiB boundary). The price is O(file size) per row: ~150 rows of ~200 bytes
/// for a Dyna run, ~5000 rows (1 MB) for a 10M-step PPO run, whose last rows then cost a 1 MB
/// write and an fsync per PPO update (docs/ppo.md gives the measured times).
///
/// Reader (read_csv_log), the documented rule: every line ends with '\n'; a last line without it
/// is a torn row (CsvAppendLog never leaves one; other writers, or a copy made mid-write, can):
/// it is not returned as a row but kept in CsvLog::torn_tail for the caller to report. Every
/// complete line must have as many comma-separated cells as the header; anything else is a
/// FormatError naming the file, the line and both counts.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace selfmodel {

/// Writer of a growing CSV log (see the file comment for the guarantees).
class CsvAppendLog {
 public:
  /// Creates or atomically replaces `path` with `header` (one line ending in '\n'). Throws
  /// IoError if the file cannot be written, std::invalid_argument if `header` is not exactly one
  /// newline-terminated line.
  CsvAppendLog(const std::filesystem::path& path, std::string_view header);

  /// Appends `row` (one line ending in '\n', as many cells as the header): the file is replaced
  /// atomically by its previous text plus the row. Throws std::invalid_argument for a malformed
  /// row and IoError if the file cannot be replaced; the file then keeps its previous rows.
  void append(std::string_view row);
  /// Ends the log; append() afterwards throws std::logic_error.
  void close() { closed_ = true; }

  /// The file.
  const std::filesystem::path& path() const { return path_; }
  /// Number of rows appended so far.
  std::int64_t rows() const { return rows_; }

 private:
  std::filesystem::path path_;
  std::string text_;  // the file's contents: header and whole rows
  std::size_t columns_ = 0;
  std::int64_t rows_ = 0;
  bool closed_ = false;
};

/// A CSV log read back: header cells, the rows of complete lines and any torn last line.
struct CsvLog {
  std::vector<std::string> header;             ///< cells of line 1
  std::vector<std::vector<std::string>> rows;  ///< complete lines 2, 3, ... (row i is line i + 2)
  std::string torn_tail;  ///< a last line without its '\n' (a torn row); empty if none
};

/// Splits one CSV line (without its newline) at commas; no quoting (our logs have none).
std::vector<std::string> split_csv_line(std::string_view line);

/// Reads a CSV log by the rule in the file comment. A trailing '\r' on a line is dropped.
/// Throws IoError if unreadable, FormatError (file, line, expected and found) if the header is
/// missing or unfinished or a complete line has the wrong number of cells.
CsvLog read_csv_log(const std::filesystem::path& path);

/// Parses a numeric cell strictly ("nan", "inf" allowed): the whole cell must be a number.
/// Throws FormatError naming `where` (e.g. "ppo.csv:12, column episode_return") otherwise.
double parse_csv_number(const std::string& cell, const std::string& where);

}  // namespace selfmodel
