#include "common/profile_text.h"

#include <gtest/gtest.h>

#include <string>

#include "common/error.h"

namespace {

const std::string kProfile =
    "# the line\n"
    "[line]\n"
    "baud = 9600  # the control's setting\n"
    "max_baud = 115200\n"
    "# baud = 300 in a comment stays\n"
    "parity = \"none\"\n";

TEST(WithTomlValue, ReplacesTheValueOfTheKeysOwnLineAndKeepsEverythingElse) {
  const std::string out = common::with_toml_value(kProfile, "baud", "38400");
  EXPECT_EQ(out,
            "# the line\n"
            "[line]\n"
            "baud = 38400\n"
            "max_baud = 115200\n"
            "# baud = 300 in a comment stays\n"
            "parity = \"none\"\n");
  EXPECT_EQ(common::with_toml_value(kProfile, "parity", "\"even\"").substr(kProfile.size() - 16),
            "parity = \"even\"\n");
}

TEST(WithTomlValue, TheFirstLineAndALastLineWithoutNewlineAreFound) {
  EXPECT_EQ(common::with_toml_value("a = 1\nb = 2", "a", "3"), "a = 3\nb = 2");
  EXPECT_EQ(common::with_toml_value("a = 1\nb = 2", "b", "4"), "a = 1\nb = 4");
}

TEST(WithTomlValue, AKeyNoLineSetsIsARuntimeErrorNamingIt) {
  try {
    common::with_toml_value(kProfile, "stop_bits", "2");
    FAIL() << "no error";
  } catch (const common::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("stop_bits"), std::string::npos) << e.what();
  }
}

}  // namespace
