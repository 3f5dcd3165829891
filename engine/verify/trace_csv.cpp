#include "engine/verify/trace_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <string_view>

#include "common/error.h"

namespace engine {
namespace {

constexpr std::string_view kHeader = "block,x,y,z,feed_mm_min";

std::string strip(std::string line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

// Parses the five fields of a row; false if it is malformed.
bool parse_row(std::string_view row, double fields[5]) {
  for (int k = 0; k < 5; ++k) {
    const std::size_t comma = row.find(',');
    const std::string_view field = k < 4 ? row.substr(0, comma) : row;
    if ((k < 4 && comma == std::string_view::npos) || field.empty()) return false;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), fields[k]);
    if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(fields[k])) return false;
    if (k < 4) row.remove_prefix(comma + 1);
  }
  return true;
}

}  // namespace

bool is_trace_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string first;
  return in && std::getline(in, first) && strip(first) == kHeader;
}

std::size_t read_trace_csv(const std::filesystem::path& path, MoveSink& sink) {
  std::ifstream in(path);
  if (!in) throw common::InputError(path.string() + ": cannot open the trace file");
  std::string line;
  if (!std::getline(in, line) || strip(line) != kHeader) {
    throw common::InputError(path.string() + ":1: not a simulator trace (expected header '" + std::string(kHeader) +
                             "')");
  }
  std::size_t line_no = 1, rows = 0;
  while (std::getline(in, line)) {
    ++line_no;
    line = strip(line);
    if (line.empty()) continue;
    double f[5];
    if (!parse_row(line, f) || f[4] < 0) {
      throw common::InputError(path.string() + ":" + std::to_string(line_no) + ": malformed trace row '" + line + "'");
    }
    const Vec3 tip{f[1], f[2], f[3]};
    if (rows == 0) {
      sink.begin(tip);
    } else {
      sink.move(f[4] == 0 ? rapid_to(tip) : feed_to(tip, f[4]));
    }
    ++rows;
  }
  if (rows == 0) throw common::InputError(path.string() + ": the trace has no rows");
  sink.end();
  return rows;
}

}  // namespace engine
