#include "selfmodel/core/log.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

#include "selfmodel/core/error.hpp"

using namespace selfmodel;

namespace {
// Restores silence and the default level after each test.
struct LogTest : ::testing::Test {
  void TearDown() override {
    set_log_sink({});
    set_log_level(LogLevel::kInfo);
  }
};
}  // namespace

TEST_F(LogTest, SilentWithoutSink) {
  EXPECT_FALSE(log_enabled(LogLevel::kError));
  log_error("nobody hears this");  // must not crash
}

TEST_F(LogTest, SinkReceivesMessagesAtOrAboveLevel) {
  std::vector<std::pair<LogLevel, std::string>> got;
  set_log_sink([&](LogLevel l, std::string_view m) { got.emplace_back(l, std::string(m)); });
  log_debug("d");
  log_info("i");
  log_warn("w");
  log_error("e");
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], std::make_pair(LogLevel::kInfo, std::string("i")));
  EXPECT_EQ(got[2].first, LogLevel::kError);
  set_log_level(LogLevel::kDebug);
  log_debug("d2");
  EXPECT_EQ(got.back().second, "d2");
  set_log_level(LogLevel::kOff);
  log_error("off");
  EXPECT_EQ(got.back().second, "d2");
  EXPECT_FALSE(log_enabled(LogLevel::kError));
}

TEST_F(LogTest, ThrowingSinkIsContainedAndReentrantSinkWorks) {
  set_log_sink([](LogLevel, std::string_view) { throw std::runtime_error("boom"); });
  EXPECT_NO_THROW(log_info("x"));
  int depth = 0, calls = 0;
  set_log_sink([&](LogLevel, std::string_view) {
    ++calls;
    if (depth++ == 0) log_info("nested");
  });
  log_info("outer");
  EXPECT_EQ(calls, 2);
}

TEST_F(LogTest, ThreadSafeUnderConcurrentLoggingAndSinkSwaps) {
  std::atomic<int> count{0};
  // The sink is deliberately not thread-safe; the logger must serialise calls.
  int unsafe_counter = 0;
  set_log_sink([&](LogLevel, std::string_view) {
    ++unsafe_counter;
    count.fetch_add(1);
  });
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([] {
      for (int i = 0; i < 2000; ++i) log_info("msg");
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(count.load(), 8000);
  EXPECT_EQ(unsafe_counter, 8000);
  std::thread swapper([&] {
    for (int i = 0; i < 200; ++i) set_log_sink([&](LogLevel, std::string_view) { count.fetch_add(1); });
  });
  for (int i = 0; i < 2000; ++i) log_warn("during swaps");
  swapper.join();
}

TEST_F(LogTest, LevelNames) {
  EXPECT_EQ(to_string(LogLevel::kWarn), "warn");
  EXPECT_EQ(parse_log_level("warning"), LogLevel::kWarn);
  EXPECT_EQ(parse_log_level("debug"), LogLevel::kDebug);
  EXPECT_THROW(parse_log_level("loud"), ConfigError);
}
