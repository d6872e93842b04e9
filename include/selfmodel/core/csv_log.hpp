#pragma once
/// @file
/// Append-only CSV logs (ppo.csv, dyna.csv: one row per PPO update or evaluation) whose rows
/// reach the file whole, and the matching strict reader.
///
/// Writer (CsvAppendLog): the header is written with write_atomic (an older file of the same
/// name is replaced whole, never mixed with new rows); each row is then appended with a single
/// write(2) of the complete line on an O_APPEND descriptor. A short or failed write (disk full,
/// file size limit) is cut back with ftruncate to the last whole row before the IoError is
/// thrown. The file is therefore always "header + whole rows", except in one case a process
/// cannot guard against: the kernel is killed or loses power, or the process is SIGKILLed in the
/// microseconds in which the kernel copies a row that spans two pages. Then at most the last
/// line is unfinished, and it has no trailing newline. (Why not rewrite-and-rename per row, which
/// would close that gap too: it rewrites the whole file at every row, O(rows²) bytes plus an
/// fsync per row; a 10M-step PPO run has ~5000 rows, ~2.5 GB rewritten. The reader's rule below
/// covers the remaining case instead.)
///
/// Reader (read_csv_log), the documented rule: every line ends with '\n'; a last line without it
/// is a torn row: it is not returned as a row but kept in CsvLog::torn_tail for the caller to
/// report. Every complete line must have as many comma-separated cells as the header; anything
/// else is a FormatError naming the file, the line and both counts.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace selfmodel {

/// Writer of an append-only CSV log (see the file comment for the guarantees).
class CsvAppendLog {
 public:
  /// Creates or atomically replaces `path` with `header` (one line ending in '\n'), then opens it
  /// for appending. Throws IoError if the file cannot be written, std::invalid_argument if
  /// `header` is not exactly one newline-terminated line.
  CsvAppendLog(const std::filesystem::path& path, std::string_view header);
  /// Closes the file (rows already appended stay).
  ~CsvAppendLog();
  CsvAppendLog(const CsvAppendLog&) = delete;
  CsvAppendLog& operator=(const CsvAppendLog&) = delete;

  /// Appends `row` (one line ending in '\n', as many cells as the header) with one write(2).
  /// Throws std::invalid_argument for a malformed row (nothing written) and IoError if the write
  /// fails or is short; the file is then cut back to its previous whole rows.
  void append(std::string_view row);
  /// Closes the file; append() afterwards throws std::logic_error.
  void close();

  /// The file.
  const std::filesystem::path& path() const { return path_; }
  /// Number of rows appended so far.
  std::int64_t rows() const { return rows_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::size_t columns_ = 0;
  std::uint64_t size_ = 0;  // bytes of whole lines in the file
  std::int64_t rows_ = 0;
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
