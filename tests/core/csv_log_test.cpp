// CsvAppendLog (rows reach the file whole: the file is replaced atomically at every row) and
// read_csv_log (a torn last line is left out, any other malformed line is an error).
#include "selfmodel/core/csv_log.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"

namespace fs = std::filesystem;
using selfmodel::CsvAppendLog;
using selfmodel::CsvLog;
using selfmodel::FormatError;
using selfmodel::IoError;
using selfmodel::read_csv_log;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("selfmodel_csv_log_" + std::to_string(::getpid()));
  fs::create_directories(d);
  fs::remove(d / name);
  return d / name;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

const char* const kHeader = "update,name,value\n";

// Row i of the kill test: 3 cells, lengths varying from about 30 to 600 bytes so that rows
// straddle page boundaries.
std::string row(int i) {
  return std::to_string(i) + "," + std::string(static_cast<std::size_t>(20 + (i * 7919) % 577), 'a' + i % 26) +
         "," + std::to_string(i * 0.5) + "\n";
}

}  // namespace

TEST(CsvAppendLog, WritesTheHeaderThenWholeRows) {
  const fs::path p = scratch("a.csv");
  {
    CsvAppendLog log(p, kHeader);
    EXPECT_EQ(selfmodel::read_file(p), kHeader);  // the header is there before any row
    log.append("1,x,0.5\n");
    log.append("2,y,nan\n");
    EXPECT_EQ(log.rows(), 2);
  }
  EXPECT_EQ(selfmodel::read_file(p), std::string(kHeader) + "1,x,0.5\n2,y,nan\n");
  const CsvLog back = read_csv_log(p);
  ASSERT_EQ(back.header, (std::vector<std::string>{"update", "name", "value"}));
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_EQ(back.rows[1], (std::vector<std::string>{"2", "y", "nan"}));
  EXPECT_TRUE(back.torn_tail.empty());
}

TEST(CsvAppendLog, ReplacesAnOlderFileWhole) {
  const fs::path p = scratch("old.csv");
  write_text(p, "an,older,file\n1,2,3\n4,5");
  CsvAppendLog log(p, kHeader);
  EXPECT_EQ(selfmodel::read_file(p), kHeader);
}

TEST(CsvAppendLog, RefusesMalformedRowsAndWritesNothing) {
  const fs::path p = scratch("bad.csv");
  CsvAppendLog log(p, kHeader);
  EXPECT_THROW(log.append("1,x,0.5"), std::invalid_argument);        // no newline
  EXPECT_THROW(log.append("1,x,0.5\n2,y,1\n"), std::invalid_argument);  // two lines
  EXPECT_THROW(log.append("1,x\n"), std::invalid_argument);          // 2 cells, header has 3
  EXPECT_EQ(selfmodel::read_file(p), kHeader);
  log.close();
  EXPECT_THROW(log.append("1,x,0.5\n"), std::logic_error);
  EXPECT_THROW(CsvAppendLog(scratch("h.csv"), "a,b"), std::invalid_argument);
}

// A write cut short by the file size limit (as by a full disk) must not leave a partial row:
// the file keeps its whole rows.
TEST(CsvAppendLog, AFailedWriteKeepsTheWholeRows) {
  const fs::path p = scratch("short.csv");
  const std::string r1 = "1,first,0.5\n", r2 = "2,second_row_that_does_not_fit,1.5\n";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    int code = 10;
    try {
      CsvAppendLog log(p, kHeader);
      const rlim_t limit = std::string(kHeader).size() + r1.size() + r2.size() / 2;
      const rlimit rl{limit, limit};
      if (::setrlimit(RLIMIT_FSIZE, &rl) != 0) ::_exit(11);
      log.append(r1);
      code = 12;
      log.append(r2);  // must throw
    } catch (const IoError& e) {
      code = std::string(e.what()).find("1 whole rows") != std::string::npos ? 0 : 13;
    } catch (...) {
      code = 14;
    }
    ::_exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: setup failed, 12: no error on the short write, 13: wrong message";
  EXPECT_EQ(selfmodel::read_file(p), std::string(kHeader) + r1);
}

// A writer SIGKILLed at random moments while it appends rows as fast as it can: every time, the
// file holds the header and rows 0..n-1, each whole, and ends with a newline (no torn row).
// (Appending each row with one write(2) on an O_APPEND descriptor failed this test: a SIGKILL
// tore a row that spanned a page boundary.)
TEST(CsvAppendLog, AWriterKilledAtRandomMomentsLeavesOnlyWholeRows) {
  std::mt19937 rng(15);
  std::uniform_int_distribution<int> delay_us(0, 100000);
  int rows_seen_max = 0, landed = 0;
  for (int kill = 0; kill < 25; ++kill) {
    const fs::path p = scratch("killed.csv");
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(ready[0]);
      CsvAppendLog log(p, kHeader);
      if (::write(ready[1], "h", 1) != 1) ::_exit(2);
      for (int i = 0; i < 300000; ++i) log.append(row(i));
      ::_exit(0);
    }
    ::close(ready[1]);
    char c = 0;
    ASSERT_EQ(::read(ready[0], &c, 1), 1);  // the header is written
    ::close(ready[0]);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    landed += WIFSIGNALED(status) ? 1 : 0;  // (a writer that finished first is checked too)
    const std::string text = selfmodel::read_file(p);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n') << "kill " << kill << ": a torn last row";
    const CsvLog log = read_csv_log(p);
    EXPECT_TRUE(log.torn_tail.empty()) << kill;
    for (std::size_t i = 0; i < log.rows.size(); ++i) {
      const std::string line = row(static_cast<int>(i));
      const std::vector<std::string> want = selfmodel::split_csv_line(line.substr(0, line.size() - 1));
      ASSERT_EQ(log.rows[i], want) << "kill " << kill << ", row " << i;
    }
    rows_seen_max = std::max(rows_seen_max, static_cast<int>(log.rows.size()));
  }
  EXPECT_GT(landed, 0) << "no kill landed while rows were being written";
  EXPECT_GT(rows_seen_max, 0);
}

TEST(ReadCsvLog, LeavesOutATornLastLine) {
  const fs::path p = scratch("torn.csv");
  write_text(p, std::string(kHeader) + "1,x,0.5\n2,y,1.");
  const CsvLog log = read_csv_log(p);
  EXPECT_EQ(log.rows.size(), 1u);
  EXPECT_EQ(log.torn_tail, "2,y,1.");
}

TEST(ReadCsvLog, RejectsMalformedFilesNamingTheLine) {
  const fs::path p = scratch("malformed.csv");
  write_text(p, std::string(kHeader) + "1,x,0.5\n2,y\n3,z,1\n");
  try {
    read_csv_log(p);
    FAIL() << "expected a FormatError";
  } catch (const FormatError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p.string() + ":3:"), std::string::npos) << m;
    EXPECT_NE(m.find("expected 3"), std::string::npos) << m;
    EXPECT_NE(m.find("found 2"), std::string::npos) << m;
  }
  write_text(p, "");
  EXPECT_THROW(read_csv_log(p), FormatError);
  write_text(p, "update,name");  // a header without its newline: the file is unfinished
  EXPECT_THROW(read_csv_log(p), FormatError);
  write_text(p, "a,b\r\n1,2\r\n");  // CRLF line ends are accepted
  EXPECT_EQ(read_csv_log(p).rows.at(0), (std::vector<std::string>{"1", "2"}));
  EXPECT_THROW(read_csv_log(scratch("missing.csv")), IoError);
}

TEST(ParseCsvNumber, IsStrict) {
  EXPECT_DOUBLE_EQ(selfmodel::parse_csv_number("1.5e3", "w"), 1500.0);
  EXPECT_TRUE(std::isnan(selfmodel::parse_csv_number("nan", "w")));
  EXPECT_TRUE(std::isinf(selfmodel::parse_csv_number("-inf", "w")));
  for (const char* bad : {"", "1.5x", "abc", "1e999", "1,2"}) {
    try {
      selfmodel::parse_csv_number(bad, "f.csv:4, column y");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("f.csv:4, column y: expected a number, found '" + std::string(bad) + "'"),
                std::string::npos) << e.what();
    }
  }
}
