#include "dnc/journal/journal_record.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

#include "dnc/journal/program_hash.h"

namespace dnc {
namespace {

std::string framed(const nlohmann::json& j) {
  const std::string body = j.dump();
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x", crc32(body));
  return std::string(crc) + " " + body + "\n";
}

}  // namespace

std::string encode(const JobRecord& r) {
  return framed({{"type", "job"},
                 {"format", r.format},
                 {"program", r.program},
                 {"size", r.size_bytes},
                 {"sha256", r.sha256_hex},
                 {"device", r.device},
                 {"baud", r.baud},
                 {"data_bits", r.data_bits},
                 {"parity", r.parity},
                 {"stop_bits", r.stop_bits},
                 {"handshake", r.handshake},
                 {"line_ending", r.line_ending},
                 {"buffer_size_bytes", r.buffer_size_bytes},
                 {"created", r.created_utc}});
}

std::string encode(const SegmentRecord& r) {
  return framed({{"type", "segment"},
                 {"segment", r.index},
                 {"restart_block", r.restart_block},
                 {"restart_offset", r.restart_offset},
                 {"preamble_bytes", r.preamble_bytes},
                 {"started", r.started_utc}});
}

std::string encode(const ProgressRecord& r) {
  return framed({{"type", "progress"},
                 {"segment", r.segment},
                 {"written_bytes", r.written_bytes},
                 {"written_block", r.written_block},
                 {"drained_bytes", r.drained_bytes},
                 {"drained_block", r.drained_block},
                 {"resume_point", r.resume_point},
                 {"t", r.elapsed_s}});
}

std::string encode(const EndRecord& r) {
  return framed({{"type", "end"},
                 {"segment", r.segment},
                 {"completed", r.completed},
                 {"reason", r.reason},
                 {"written_bytes", r.written_bytes},
                 {"written_block", r.written_block}});
}

std::string utc_now_iso() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

}  // namespace dnc
