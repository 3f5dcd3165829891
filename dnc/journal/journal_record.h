#pragma once
// The records of a job journal (docs/journal-format.md). On disk each record is one line:
//   <crc32 of the JSON, 8 lowercase hex> <space> <JSON object> <LF>
// The first record is the job; each send (the first stream and every resume) opens a segment; progress
// records follow; an end record closes a segment ("completed" closes the job for good).
#include <cstdint>
#include <optional>
#include <string>

namespace dnc {

struct JobRecord {  // "type":"job"
  int format = 1;
  std::string program;  // absolute path of the program
  std::uintmax_t size_bytes = 0;
  std::string sha256_hex;
  std::string device;  // port the job was started on
  int baud = 0;
  int data_bits = 8;
  std::string parity;  // none/even/odd
  int stop_bits = 1;
  std::string handshake;              // xonxoff/rtscts/none
  std::string line_ending;            // LF/CRLF: wire bytes per block depend on it
  std::size_t buffer_size_bytes = 0;  // the controller's reload buffer when the job started
  std::string created_utc;
};

struct SegmentRecord {                // "type":"segment"
  int index = 0;                      // 0 for the first stream, 1.. for resumes
  std::size_t restart_block = 1;      // first program line sent verbatim (1-based line number)
  std::uintmax_t restart_offset = 0;  // its byte offset in the program file
  std::uintmax_t preamble_bytes = 0;  // wire bytes before the first program byte (leader, re-entry preamble)
  std::string started_utc;
};

struct ProgressRecord {  // "type":"progress"
  int segment = 0;
  std::uintmax_t written_bytes = 0;  // wire bytes of this segment handed to the kernel
  std::size_t written_block = 0;     // last program line written whole (0: none yet)
  std::uintmax_t drained_bytes = 0;  // of those, bytes that left our side (modelled wire and TIOCOUTQ)
  std::size_t drained_block = 0;     // last program line drained whole
  std::size_t resume_point = 0;      // last resume point whose block was written (0: none)
  double elapsed_s = 0;
};

struct EndRecord {  // "type":"end"
  int segment = 0;
  bool completed = false;  // true: the whole program and the end-of-transmission were sent
  std::string reason;      // why it stopped ("completed", "line lost: ...", "interrupted")
  std::uintmax_t written_bytes = 0;
  std::size_t written_block = 0;
};

/// Encodes a record as its on-disk line (with CRC and LF).
std::string encode(const JobRecord& r);
std::string encode(const SegmentRecord& r);
std::string encode(const ProgressRecord& r);
std::string encode(const EndRecord& r);

/// Current UTC time as 2026-12-14T13:09:49Z.
std::string utc_now_iso();

}  // namespace dnc
