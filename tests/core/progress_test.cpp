#include "selfmodel/core/progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace selfmodel;

namespace {

struct FakeClock {
  double t = 0;
  ProgressPrinter::Clock fn() {
    return [this] { return t; };
  }
};

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

ProgressEvent ev(std::int64_t done, std::int64_t total, double loss = 0.5) {
  ProgressEvent e;
  e.stage = "ppo";
  e.done = done;
  e.total = total;
  e.unit = "steps";
  e.metrics = {{"loss", loss}, {"return", 12.25}};
  return e;
}

}  // namespace

TEST(Progress, FormatDuration) {
  EXPECT_EQ(format_duration(0), "0:00");
  EXPECT_EQ(format_duration(75), "1:15");
  EXPECT_EQ(format_duration(3723), "1:02:03");
  EXPECT_EQ(format_duration(NAN), "?");
}

TEST(Progress, PlainModeThrottlesAndAlwaysPrintsFinal) {
  std::ostringstream out;
  FakeClock clock;
  ProgressPrinter::Options o;
  o.tty = false;
  o.interval_s = 10;
  ProgressPrinter p(out, o, clock.fn());
  p.update(ev(0, 1000));  // first event of a stage: printed
  for (int i = 1; i < 100; ++i) {
    clock.t = i * 0.25;   // 25 s in total
    p.update(ev(i * 5, 1000));
  }
  // First line plus one every 10 s (at 10 and 20 s).
  EXPECT_EQ(count_lines(out.str()), 3) << out.str();
  clock.t = 30;
  p.update(ev(1000, 1000, 0.125));
  p.update(ev(1000, 1000, 0.125));  // repeated final event: printed once
  const std::string s = out.str();
  EXPECT_EQ(count_lines(s), 4) << s;
  EXPECT_NE(s.find("ppo: done 1000/1000 in 0:30 (33.33 steps/s) loss=0.125 return=12.25\n"),
            std::string::npos) << s;
  EXPECT_EQ(s.find('\r'), std::string::npos);
  EXPECT_EQ(s.find("\033"), std::string::npos);
}

TEST(Progress, PlainLineShowsPercentRateEta) {
  std::ostringstream out;
  FakeClock clock;
  ProgressPrinter p(out, {}, clock.fn());
  p.update(ev(0, 100));
  clock.t = 10;
  p.update(ev(25, 100));
  // 25 steps in 10 s = 2.5 steps/s; 75 left = 30 s.
  EXPECT_NE(out.str().find("ppo: 25/100 (25.0%), 2.5 steps/s, ETA 0:30 loss=0.5 return=12.25\n"),
            std::string::npos) << out.str();
}

TEST(Progress, TtyModeRedrawsOneLineWithBar) {
  std::ostringstream out;
  FakeClock clock;
  ProgressPrinter::Options o;
  o.tty = true;
  o.bar_width = 10;
  ProgressPrinter p(out, o, clock.fn());
  p.update(ev(0, 100));
  clock.t = 0.05;
  p.update(ev(1, 100));  // within redraw interval: skipped
  clock.t = 5;
  p.update(ev(50, 100));
  std::string s = out.str();
  EXPECT_EQ(count_lines(s), 0);
  EXPECT_NE(s.find("\rppo [#####-----]  50.0% 50/100 10 steps/s ETA 0:05 loss=0.5"),
            std::string::npos) << s;
  clock.t = 10;
  p.update(ev(100, 100));
  s = out.str();
  EXPECT_EQ(count_lines(s), 1);
  EXPECT_NE(s.find("[##########] 100.0% 100/100 10 steps/s in 0:10"), std::string::npos) << s;
}

TEST(Progress, NewStageStartsNewLineAndUnknownTotal) {
  std::ostringstream out;
  FakeClock clock;
  ProgressPrinter::Options o;
  o.tty = true;
  ProgressPrinter p(out, o, clock.fn());
  p.update(ev(3, 10));
  ProgressEvent e;
  e.stage = "fit";
  e.done = 7;
  p.update(e);  // total unknown
  p.finish();
  const std::string s = out.str();
  EXPECT_EQ(count_lines(s), 2) << s;
  EXPECT_NE(s.find("\rfit 7 ? it/s"), std::string::npos) << s;
}

TEST(Progress, CallbackAndReportHelper) {
  std::ostringstream out;
  FakeClock clock;
  ProgressPrinter p(out, {}, clock.fn());
  ProgressCallback cb = p.callback();
  report_progress(cb, ev(1, 2));
  report_progress(ProgressCallback{}, ev(1, 2));  // no listener: no-op
  EXPECT_EQ(count_lines(out.str()), 1);
}

TEST(Progress, RenameAndPrefixStage) {
  std::vector<std::string> seen;
  const ProgressCallback sink = [&](const ProgressEvent& e) { seen.push_back(e.stage + ":" + std::to_string(e.done)); };
  rename_stage(sink, "imagined PPO")(ev(5, 10));
  // As train_dyna_iterative chains them: PPO → train_dyna's rename → the round's prefix.
  rename_stage(prefix_stage(sink, "round 2/3: "), "imagined PPO")(ev(7, 10));
  prefix_stage(sink, "round 1/3: ")(ev(1, 10));
  EXPECT_EQ(seen, (std::vector<std::string>{"imagined PPO:5", "round 2/3: imagined PPO:7", "round 1/3: ppo:1"}));
  EXPECT_FALSE(static_cast<bool>(rename_stage({}, "x")));
  EXPECT_FALSE(static_cast<bool>(prefix_stage({}, "x")));
}

TEST(Progress, EachPhaseRateCountsOnlyItsOwnTime) {
  // Round 1's PPO, 100 s of other work, then round 2's PPO: round 2's rate is its own
  // (1000 steps in 1 s), not 2000 steps over the 102 s since round 1 began.
  std::ostringstream out;
  FakeClock clock;
  ProgressPrinter p(out, ProgressPrinter::Options{false, 0.0, 0.1, 24}, clock.fn());
  const ProgressCallback cb = p.callback();
  prefix_stage(cb, "round 1/2: ")(ev(1000, 2000));
  clock.t = 1;
  prefix_stage(cb, "round 1/2: ")(ev(2000, 2000));
  clock.t = 101;
  prefix_stage(cb, "round 2/2: ")(ev(1000, 3000));
  clock.t = 102;
  prefix_stage(cb, "round 2/2: ")(ev(2000, 3000));
  const std::string s = out.str();
  EXPECT_NE(s.find("round 2/2: ppo: 2000/3000 (66.7%), 1000 steps/s"), std::string::npos) << s;
}
