// Does the line keep up with the program: the post's bytes a second against what a port carries.
#include "dnc/flow/line_rate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// A finishing program of dense short blocks: 12,000 B/s at its peak, 9,000 on average.
engine::PostReport dense_program() {
  engine::PostReport report;
  report.bytes = 600'000;
  report.lines = 24'000;
  report.mean_bytes_per_s = 9000;
  report.peak_bytes_per_s = 12000;
  return report;
}

TEST(LineRate, WarnsWhenThePortIsSlowerThanTheProgramNamingBothRates) {
  common::PortProfile slow;
  slow.name = "slow";
  slow.baud = 19200;
  const std::string warning = dnc::line_rate_warning(dense_program(), slow);
  EXPECT_NE(warning.find("12000 B/s"), std::string::npos) << warning;
  EXPECT_NE(warning.find("1920 B/s"), std::string::npos) << warning;
  EXPECT_NE(warning.find("'slow'"), std::string::npos) << warning;
  EXPECT_NE(warning.find("(19200 baud)"), std::string::npos) << warning;
  common::PortProfile fast;
  fast.baud = 4000000;
  EXPECT_EQ(dnc::line_rate_warning(dense_program(), fast), "");
  EXPECT_EQ(dnc::line_rate_warning(engine::PostReport{}, slow), "");  // an empty program needs no line
}

// CR LF framing adds a byte per line: a port just fast enough for LF is too slow for CR LF.
TEST(LineRate, CrLfFramingCountsTheCarriageReturns) {
  common::PortProfile exact;
  exact.name = "exact";
  exact.data_bits = 8;
  exact.stop_bits = 1;
  exact.baud = 120000;  // 10 bits a byte: exactly 12,000 B/s
  ASSERT_DOUBLE_EQ(exact.line_bytes_per_s(), 12000);
  EXPECT_EQ(dnc::line_rate_warning(dense_program(), exact), "");
  exact.line_ending = common::LineEnding::CrLf;
  EXPECT_NE(dnc::line_rate_warning(dense_program(), exact), "");
}

}  // namespace
