#include "simulator/faults/fault_spec.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace simulator {
namespace {

TEST(FaultSpec, ParsesEveryForm) {
  const FaultPlan p = parse_faults({"drop-at-byte=1200", "reset-at-block=7", "noise=0.25@seed=9",
                                    "hold-xoff-ms=1500@block=30", "hold-xoff-ms=10@block=40", "power-off-at-block=99"});
  EXPECT_EQ(*p.drop_at_byte, 1200u);
  EXPECT_EQ(*p.reset_at_block, 7u);
  EXPECT_DOUBLE_EQ(p.noise_probability, 0.25);
  EXPECT_EQ(p.noise_seed, 9u);
  ASSERT_EQ(p.holds.size(), 2u);
  EXPECT_EQ(p.holds[0].block, 30u);
  EXPECT_DOUBLE_EQ(p.holds[0].duration_ms, 1500);
  EXPECT_EQ(*p.power_off_at_block, 99u);
}

TEST(FaultSpec, RejectsMalformedSpecsNamingThem) {
  for (const char* bad : {"drop-at-byte=", "drop-at-byte=x", "drop-at-byte=0", "noise=1.5", "noise=0.1@sed=1",
                          "hold-xoff-ms=100", "hold-xoff-ms=100@block=0", "reset-at-block=3@x", "explode=1"}) {
    try {
      parse_faults({bad});
      ADD_FAILURE() << bad << " accepted";
    } catch (const common::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(NoiseInjector, CorruptsAboutTheGivenShareDeterministically) {
  NoiseInjector a(0.1, 42), b(0.1, 42), c(0.1, 43);
  std::string sa, sb, sc;
  for (int i = 0; i < 20000; ++i) {
    sa.push_back(a.apply('G'));
    sb.push_back(b.apply('G'));
    sc.push_back(c.apply('G'));
  }
  EXPECT_EQ(sa, sb) << "same seed, same corruption";
  EXPECT_NE(sa, sc);
  EXPECT_NEAR(static_cast<double>(a.corrupted()) / 20000.0, 0.1, 0.01);
  for (char ch : sa) EXPECT_EQ(static_cast<unsigned char>(ch) & 0x80, 0) << "stays 7-bit";
  NoiseInjector off(0, 1);
  EXPECT_EQ(off.apply('X'), 'X');
  EXPECT_EQ(off.corrupted(), 0u);
}

}  // namespace
}  // namespace simulator
