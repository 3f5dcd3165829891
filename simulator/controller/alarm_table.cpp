#include "simulator/controller/alarm_table.h"

#include "common/profile_locator.h"
#include "common/profile_reader.h"

namespace simulator {

const char* to_string(AlarmKind kind) {
  switch (kind) {
    case AlarmKind::SyntaxError:
      return "syntax_error";
    case AlarmKind::BufferOverflow:
      return "buffer_overflow";
    case AlarmKind::DataTimeout:
      return "data_timeout";
    case AlarmKind::EndOfFile:
      return "end_of_file";
    case AlarmKind::AxisLimit:
      return "axis_limit";
    case AlarmKind::LineError:
      return "line_error";
  }
  return "?";
}

AlarmTable AlarmTable::load(const std::filesystem::path& path) {
  common::ProfileReader r(path);
  AlarmTable table;
  for (std::size_t i = 0; i < kAlarmKinds; ++i) {
    const std::string section = to_string(static_cast<AlarmKind>(i));
    AlarmDefinition& def = table.entries_[i];
    def.number = static_cast<int>(r.integer(section + ".number", 1, 999999));
    def.text = r.string(section + ".text");
    if (def.text.empty()) r.fail(section + ".text", "must not be empty");
    def.stops =
        r.choice(section + ".stops", {"program", "reading"}) == "reading" ? AlarmStops::Reading : AlarmStops::Program;
  }
  r.finish();
  return table;
}

AlarmTable AlarmTable::load_default() { return load(common::config_dir() / "alarms.toml"); }

}  // namespace simulator
