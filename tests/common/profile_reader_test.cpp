#include "common/profile_reader.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace {

using common::InputError;
using common::ProfileReader;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProfileReader, ReadsTypedValuesInRange) {
  ProfileReader r("a = 3\nb = 2.5\n[t]\nc = \"x\"\nd = true\n", "mem.toml");
  EXPECT_EQ(r.integer("a", 0, 10), 3);
  EXPECT_DOUBLE_EQ(r.number("b", 0, 10), 2.5);
  EXPECT_DOUBLE_EQ(r.number("a", 0, 10), 3.0);  // an integer is a number too
  EXPECT_EQ(r.string("t.c"), "x");
  EXPECT_TRUE(r.boolean("t.d"));
  EXPECT_NO_THROW(r.finish());
}

TEST(ProfileReader, RejectsUnknownKeyWithFileLineAndKey) {
  ProfileReader r("a = 3\n[line]\nbaud_rate = 9600\n", "port.toml");
  r.integer("a", 0, 10);
  const auto msg = message_of([&] { r.finish(); });
  EXPECT_EQ(msg, "port.toml:3: line.baud_rate: unknown key");
}

TEST(ProfileReader, RejectsWrongType) {
  ProfileReader r("baud = \"fast\"\n", "p.toml");
  EXPECT_EQ(message_of([&] { r.integer("baud", 1, 10); }), "p.toml: baud: expected an integer, found a string");
}

TEST(ProfileReader, RejectsFloatWhereIntegerRequired) {
  ProfileReader r("bits = 7.5\n", "p.toml");
  EXPECT_EQ(message_of([&] { r.integer("bits", 7, 8); }), "p.toml: bits: expected an integer, found a number");
}

TEST(ProfileReader, RejectsOutOfRange) {
  ProfileReader r("r = -1.5\n", "t.toml");
  EXPECT_EQ(message_of([&] { r.number("r", 0.01, 100); }), "t.toml: r: -1.5 is out of range [0.01, 100]");
}

TEST(ProfileReader, RejectsNonFiniteNumber) {
  ProfileReader r("r = nan\n", "t.toml");
  EXPECT_EQ(message_of([&] { r.number("r", 0, 1); }), "t.toml: r: must be finite");
}

TEST(ProfileReader, RejectsMissingRequiredKey) {
  ProfileReader r("x = 1\n", "t.toml");
  EXPECT_EQ(message_of([&] { r.string("name"); }), "t.toml: name: missing (a string is required)");
}

TEST(ProfileReader, RejectsChoiceOutsideList) {
  ProfileReader r("parity = \"mark\"\n", "t.toml");
  EXPECT_EQ(message_of([&] {
              r.choice("parity", {"none", "even", "odd"});
            }),
            "t.toml: parity: 'mark' is not one of: none, even, odd");
}

TEST(ProfileReader, SyntaxErrorNamesLineAndColumn) {
  const auto msg = message_of([] { ProfileReader r("a = 1\nb = = 2\n", "bad.toml"); });
  EXPECT_EQ(msg.rfind("bad.toml:2:", 0), 0u) << msg;
}

TEST(ProfileReader, OptionalKeysKeepDefaultsAndAreChecked) {
  ProfileReader r("b = 500\n", "t.toml");
  EXPECT_EQ(r.integer_or("a", 7, 0, 10), 7);
  EXPECT_THROW(r.integer_or("b", 7, 0, 10), InputError);
}

TEST(ProfileReader, MissingFileIsInputError) {
  EXPECT_EQ(message_of([] { ProfileReader r(std::filesystem::path("/nonexistent/x.toml")); }),
            "/nonexistent/x.toml: no such file");
}

}  // namespace
