#pragma once
// AlarmTable: the alarms the simulated control can raise, read from config/alarms.toml (number, text, what it
// stops), after grbl's table of status codes: code names the kind, the table gives what the operator sees.
#include <array>
#include <filesystem>
#include <string>

namespace simulator {

enum class AlarmKind { SyntaxError, BufferOverflow, DataTimeout, EndOfFile, AxisLimit, LineError };
inline constexpr std::size_t kAlarmKinds = 6;

/// What an alarm stops (see config/alarms.toml).
enum class AlarmStops { Program, Reading };

struct AlarmDefinition {
  int number = 0;
  std::string text;
  AlarmStops stops = AlarmStops::Program;
};

/// One alarm as raised: the table's entry plus where and why.
struct RaisedAlarm {
  AlarmKind kind = AlarmKind::SyntaxError;
  int number = 0;
  std::string text;
  std::size_t block = 0;  // program block (line) number, 0 when no block applies
  std::string reason;     // e.g. the parser's message, the axis and value
  double simulated_time_s = 0;
};

class AlarmTable {
 public:
  /// Reads `path` with common::ProfileReader; every kind must be present (InputError naming file and key).
  static AlarmTable load(const std::filesystem::path& path);
  /// config_dir()/alarms.toml.
  static AlarmTable load_default();

  const AlarmDefinition& at(AlarmKind kind) const { return entries_[static_cast<std::size_t>(kind)]; }

 private:
  std::array<AlarmDefinition, kAlarmKinds> entries_;
};

/// "syntax_error", "buffer_overflow", ... : the table's section names and the report's "kind" values.
const char* to_string(AlarmKind kind);

}  // namespace simulator
