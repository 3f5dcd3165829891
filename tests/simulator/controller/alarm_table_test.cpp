#include "simulator/controller/alarm_table.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "support/temp_dir.h"

namespace simulator {
namespace {

TEST(AlarmTable, BundledTableHasEveryAlarm) {
  const AlarmTable t = AlarmTable::load_default();
  EXPECT_EQ(t.at(AlarmKind::SyntaxError).number, 12080);
  EXPECT_EQ(t.at(AlarmKind::EndOfFile).number, 14000);
  EXPECT_EQ(t.at(AlarmKind::DataTimeout).number, 15150);
  EXPECT_EQ(t.at(AlarmKind::AxisLimit).number, 10720);
  EXPECT_FALSE(t.at(AlarmKind::BufferOverflow).text.empty());
  EXPECT_EQ(t.at(AlarmKind::SyntaxError).stops, AlarmStops::Program);
}

TEST(AlarmTable, MissingEntryAndUnknownKeyAreNamed) {
  test_support::TempDir dir;
  const auto partial = dir.write("a.toml", "[syntax_error]\nnumber = 1\ntext = \"x\"\nstops = \"program\"\n");
  try {
    AlarmTable::load(partial);
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("buffer_overflow.number"), std::string::npos) << e.what();
  }
  std::string all;
  for (std::size_t k = 0; k < kAlarmKinds; ++k)  // every kind the table must have
    all +=
        std::string("[") + to_string(static_cast<AlarmKind>(k)) + "]\nnumber = 5\ntext = \"t\"\nstops = \"reading\"\n";
  EXPECT_EQ(AlarmTable::load(dir.write("b.toml", all)).at(AlarmKind::AxisLimit).stops, AlarmStops::Reading);
  EXPECT_THROW(AlarmTable::load(dir.write("c.toml", all + "[extra]\nnumber = 1\n")), common::InputError);
}

}  // namespace
}  // namespace simulator
