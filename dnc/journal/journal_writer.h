#pragma once
// JournalWriter: appends records to a job journal (O_APPEND) and makes them durable (fdatasync), at every
// resume point and at least once a second (the streamer decides).
// The streaming loop must never wait for the disk (at 115200 baud 1 ms is 11 bytes of line, and a write()
// can block behind an fsync of the same file), so append() only queues the record; a background thread
// writes it and, when asked, fdatasyncs. A journal that lags the wire by a few records is safe: resume
// then restarts earlier, never later. sync() waits until everything queued is written and on disk (end
// records, before a job reports how it ended); the destructor does the same.
//
// Write-ahead: the journal's disk space is reserved ahead of its end (fallocate, the file's size unchanged),
// 64 KiB at a time and topped up by the background thread, so a record the streamer queues never finds the
// disk full. room_bytes() says how much is reserved and not yet used: the streamer sends no further block
// when that is too little to record it (a full disk, a file size limit), and stops at a block boundary with
// a resumable journal. On a file system that cannot reserve (no fallocate) room is unlimited, as before.
#include <chrono>
#include <cstdint>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "dnc/journal/journal_record.h"

namespace dnc {

class JournalWriter {
 public:
  /// Creates (or replaces) `path` holding `job` and its first segment, written atomically and fsynced.
  /// Throws RuntimeError naming the path if it cannot; the caller checks beforehand that no unfinished job
  /// lives there (require_free_for_new_job in journal_reader.h).
  static std::unique_ptr<JournalWriter> create(const std::filesystem::path& path, const JobRecord& job,
                                               const SegmentRecord& first);
  /// Opens an existing journal for appending (resume). A torn last record (`torn_tail_bytes` at the end, as
  /// read_journal reports it) is cut off first and the cut made durable: a record appended after torn bytes
  /// would share their line and read back as corrupt. Throws RuntimeError naming the path.
  static std::unique_ptr<JournalWriter> append_to(const std::filesystem::path& path, std::uint64_t torn_tail_bytes = 0);

  JournalWriter(std::filesystem::path path, int fd);  // use create() / append_to()
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  /// Queues one encoded record; `durable`: fdatasync once it is written. Never blocks on the disk. Throws
  /// RuntimeError when an earlier background write or fsync failed.
  void append(std::string encoded_record, bool durable);
  /// Waits until everything queued is written and fdatasynced; throws RuntimeError on failure.
  void sync();
  /// Bytes reserved on disk beyond the records queued so far (UINT64_MAX where nothing can be reserved).
  std::uint64_t room_bytes() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  void writer_loop();
  void reserve_ahead();                     // tops the reservation up to kReserveChunk ahead of the end; no lock held
  int write_all(const std::string& bytes);  // 0 or errno
  [[noreturn]] void fail_with(int err, const char* what) const;
  std::filesystem::path path_;
  int fd_ = -1;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::deque<std::string> queue_;
  bool sync_wanted_ = false;
  bool busy_ = false;
  bool stopping_ = false;
  int errno_ = 0;
  const char* failed_op_ = "";
  std::uint64_t queued_end_ = 0;    // the file's size once every queued record is written
  std::uint64_t reserved_end_ = 0;  // disk reserved up to this offset
  bool can_reserve_ = true;
  std::thread writer_;
};

}  // namespace dnc
