// Punched-tape framing of a program the control sends: leader, CR, EOT and trailer.
#include "dnc/receive/punch_framer.h"

#include <gtest/gtest.h>

#include <string>

namespace dnc {
namespace {

TEST(PunchFramer, DropsTheLeaderCrAndTrailerAndEndsAtEot) {
  PunchFramer f(0x1A);
  const std::string wire = std::string(8, '\0') + "\r\n\x11" + "%_N_A_MPF\r\nN10 G1 X1\r\nM30\r\n\x1a" + "junk";
  f.feed(wire.data(), 5);  // in pieces, as the line delivers them
  EXPECT_FALSE(f.started());
  f.feed(wire.data() + 5, wire.size() - 5);
  EXPECT_TRUE(f.started());
  EXPECT_TRUE(f.ended());
  EXPECT_EQ(f.text(), "%_N_A_MPF\nN10 G1 X1\nM30\n");
}

TEST(PunchFramer, WithoutAnEotCharacterOnlyTheIdleTimeEndsIt) {
  PunchFramer f(std::nullopt);
  const std::string wire =
      "%MPF12\nX1\n\x1a"
      "X2\n";
  f.feed(wire.data(), wire.size());
  EXPECT_FALSE(f.ended());
  EXPECT_EQ(f.text(), "%MPF12\nX1\nX2\n") << "0x1A is just a control character here";
}

TEST(PunchFramer, KeepsSeveralProgramsInOrderAndAPercentInsideALineIsNotAHeader) {
  PunchFramer f(0x1A);
  const std::string wire = "x%no\n%_N_A_MPF\nM30\n%_N_B_SPF\nM17\n\x1a";
  f.feed(wire.data(), wire.size());
  EXPECT_EQ(f.text(), "%_N_A_MPF\nM30\n%_N_B_SPF\nM17\n");
  EXPECT_EQ(f.dropped_bytes(), 5u + 1u);  // "x%no\n" before the header, the EOT
}

}  // namespace
}  // namespace dnc
