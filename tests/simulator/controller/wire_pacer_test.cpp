#include "simulator/controller/wire_pacer.h"

#include <gtest/gtest.h>

namespace simulator {
namespace {

TEST(WirePacer, HandsOutTheLineRateOverTime) {
  WirePacer p(1920.0, 1000.0);  // 19200 baud 8N1
  p.advance_to(10.0);
  EXPECT_EQ(p.available(), 0u) << "no credit before time passes";
  std::size_t taken = 0;
  for (int ms = 1; ms <= 1000; ++ms) {
    p.advance_to(10.0 + ms / 1000.0);
    const std::size_t n = p.available();
    p.consume(n);
    taken += n;
  }
  EXPECT_NEAR(static_cast<double>(taken), 1920.0, 2.0);
}

TEST(WirePacer, IdleCreditIsCappedAtTheBurst) {
  WirePacer p(11520.0, 64.0);
  p.advance_to(0);
  p.advance_to(5.0);  // five idle seconds
  EXPECT_EQ(p.available(), 64u);
  p.consume(64);
  EXPECT_EQ(p.available(), 0u);
  EXPECT_NEAR(p.seconds_until(10), 10.0 / 11520.0, 1e-9);
  p.reset_credit();
  EXPECT_EQ(p.available(), 0u);
}

}  // namespace
}  // namespace simulator

namespace simulator {
namespace {

TEST(WirePacer, CreditFromAStallDatesTheBytesBack) {
  WirePacer p(1000.0, 100.0);
  p.advance_to(0);
  p.advance_to(0.05);  // we were away 50 ms: 50 bytes were on the line meanwhile
  EXPECT_NEAR(p.lateness_s(10), 0.040, 1e-9) << "byte 10 of 50 arrived 40 ms ago";
  EXPECT_NEAR(p.lateness_s(50), 0.0, 1e-9);
}

}  // namespace
}  // namespace simulator

namespace simulator {
namespace {

// Credit from a stretch where the line was found empty must not date later bytes back into it: a sender
// bursting after an idle spell would otherwise look as if the line had carried its bytes already.
TEST(WirePacer, CreditLapsesWhenTheLineIsFoundEmpty) {
  WirePacer p(1000.0, 100.0);
  p.advance_to(0);
  p.advance_to(0.0405);  // 40.5 bytes of credit, and nothing was waiting
  p.line_idle();
  EXPECT_EQ(p.available(), 0u);
  EXPECT_NEAR(p.seconds_until(1), 0.0005, 1e-9) << "the half byte in transit is kept";
  p.advance_to(0.0505);
  EXPECT_EQ(p.available(), 10u) << "only the time since the line was found empty counts";
}

}  // namespace
}  // namespace simulator
