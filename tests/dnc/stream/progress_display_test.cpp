#include "dnc/stream/progress_display.h"

#include <gtest/gtest.h>

#include <sstream>

namespace dnc {
namespace {

TEST(ProgressDisplay, BarShowsPercentBlockRateEtaAndState) {
  std::ostringstream out;
  ProgressDisplay bar(ProgressDisplay::Style::Bar, out);
  bar.update({500, 1000, 42, 100.0, FlowState::Held, 12.4}, std::chrono::steady_clock::now());
  const std::string s = out.str();
  EXPECT_EQ(s.front(), '\r');
  EXPECT_NE(s.find("[############............]"), std::string::npos) << s;
  EXPECT_NE(s.find(" 50.0%"), std::string::npos) << s;
  EXPECT_NE(s.find("block 42"), std::string::npos) << s;
  EXPECT_NE(s.find("100 B/s"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA 0:00:05"), std::string::npos) << s;
  EXPECT_NE(s.find("held by XOFF for 12 s"), std::string::npos) << s;
  bar.finish("completed: summary");
  EXPECT_NE(out.str().find("\ncompleted: summary\n"), std::string::npos);
}

TEST(ProgressDisplay, LinesAreRateLimitedButLogEveryStateChange) {
  std::ostringstream out;
  ProgressDisplay lines(ProgressDisplay::Style::Lines, out);
  const auto t0 = std::chrono::steady_clock::now();
  lines.update({10, 1000, 1, 50, FlowState::Released, 0}, t0);
  lines.update({20, 1000, 2, 50, FlowState::Released, 0}, t0 + std::chrono::seconds(1));       // too soon
  lines.update({30, 1000, 3, 50, FlowState::WaitingForXon, 0}, t0 + std::chrono::seconds(2));  // state change
  const std::string s = out.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 2) << s;
  EXPECT_NE(s.find("waiting for XON"), std::string::npos) << s;
  EXPECT_EQ(s.find('\r'), std::string::npos);
}

TEST(ProgressDisplay, ClockText) {
  EXPECT_EQ(clock_text(3725), "1:02:05");
  EXPECT_EQ(clock_text(-1), "--:--");
}

}  // namespace
}  // namespace dnc
