#include "dnc/journal/journal_reader.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "dnc/journal/program_hash.h"

namespace dnc {
namespace {

class Corrupt {
 public:
  Corrupt(const std::filesystem::path& path, std::size_t line) : path_(path), line_(line) {}
  [[noreturn]] void operator()(const std::string& reason) const {
    throw common::InputError(path_.string() + ":" + std::to_string(line_) + ": corrupt journal (" + reason + ")");
  }

 private:
  const std::filesystem::path& path_;
  std::size_t line_;
};

nlohmann::json checked_json(const std::string& line, const Corrupt& corrupt) {
  if (line.size() < 10 || line[8] != ' ') corrupt("no CRC field");
  const std::string body = line.substr(9);
  char expected[16];
  std::snprintf(expected, sizeof expected, "%08x", crc32(body));
  if (line.compare(0, 8, expected) != 0) corrupt("CRC mismatch");
  try {
    return nlohmann::json::parse(body);
  } catch (const std::exception& e) {
    corrupt(std::string("JSON: ") + e.what());
  }
}

void apply(const nlohmann::json& j, JournalState& s, const Corrupt& corrupt) {
  const std::string type = j.at("type").get<std::string>();
  if (s.records == 0 && type != "job") corrupt("first record is '" + type + "', not 'job'");
  // After a completed send only a new segment may follow: the operator resumed a job the control did not
  // finish (resume --unfinished).
  if (s.completed() && type != "segment") corrupt("record after the job completed");
  if (type == "job") {
    if (s.records != 0) corrupt("second job record");
    s.job.format = j.at("format");
    if (s.job.format != 1) corrupt("format " + std::to_string(s.job.format) + " is not 1");
    s.job.program = j.at("program");
    s.job.size_bytes = j.at("size");
    s.job.sha256_hex = j.at("sha256");
    s.job.device = j.at("device");
    s.job.baud = j.at("baud");
    s.job.data_bits = j.at("data_bits");
    s.job.parity = j.at("parity");
    s.job.stop_bits = j.at("stop_bits");
    s.job.handshake = j.at("handshake");
    s.job.line_ending = j.at("line_ending");
    s.job.buffer_size_bytes = j.at("buffer_size_bytes");
    s.job.created_utc = j.at("created");
  } else if (type == "segment") {
    SegmentRecord seg;
    seg.index = j.at("segment");
    if (seg.index != s.segments) corrupt("segment " + std::to_string(seg.index) + " out of order");
    seg.restart_block = j.at("restart_block");
    seg.restart_offset = j.at("restart_offset");
    seg.preamble_bytes = j.at("preamble_bytes");
    seg.started_utc = j.at("started");
    s.segment = seg;
    s.progress.reset();
    s.end.reset();
    ++s.segments;
  } else if (type == "progress" || type == "end") {
    if (s.segments == 0 || j.at("segment").get<int>() != s.segment.index) corrupt(type + " of no open segment");
    if (s.end) corrupt(type + " after the segment's end record");
    if (type == "progress") {
      ProgressRecord p;
      p.segment = j.at("segment");
      p.written_bytes = j.at("written_bytes");
      p.written_block = j.at("written_block");
      p.drained_bytes = j.at("drained_bytes");
      p.drained_block = j.at("drained_block");
      p.resume_point = j.at("resume_point");
      p.elapsed_s = j.at("t");
      s.progress = p;
    } else {
      EndRecord e;
      e.segment = j.at("segment");
      e.completed = j.at("completed");
      e.reason = j.at("reason");
      e.written_bytes = j.at("written_bytes");
      e.written_block = j.at("written_block");
      s.end = e;
    }
  } else {
    corrupt("unknown record type '" + type + "'");
  }
  ++s.records;
}

}  // namespace

JournalState read_journal(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw common::InputError(path.string() + ": no such journal (cannot open it)");
  JournalState state;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const Corrupt corrupt(path, line_number);
    if (in.eof()) {  // no LF after it: the write was torn, unless it is only the tail of a complete file
      state.torn_tail_bytes = line.size();
      break;
    }
    if (line.find_first_not_of('\0') == std::string::npos && !line.empty()) {
      // A run of NUL bytes: allowed only as the file's tail (a file system's unwritten blocks).
      std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (rest.find_first_not_of(std::string("\0\n", 2)) != std::string::npos) corrupt("NUL bytes mid-file");
      state.torn_tail_bytes = line.size() + 1 + rest.size();
      break;
    }
    try {
      apply(checked_json(line, corrupt), state, corrupt);
    } catch (const nlohmann::json::exception& e) {
      corrupt(std::string("field: ") + e.what());
    }
  }
  if (state.records == 0) Corrupt(path, 1)("no job record");
  if (state.segments == 0) Corrupt(path, line_number)("no segment record");
  return state;
}

void require_free_for_new_job(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return;
  const JournalState state = read_journal(path);
  if (!state.completed()) {
    throw common::InputError(path.string() +
                             ": journal of an unfinished job; resume it with 'spiraldnc resume "
                             "--journal " +
                             path.string() + "' or remove the file");
  }
}

}  // namespace dnc
