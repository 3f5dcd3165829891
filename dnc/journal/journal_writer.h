#pragma once
// JournalWriter: appends records to a job journal (O_APPEND) and makes them durable (fdatasync) when asked,
// at every resume point and at least once a second (the streamer decides; sync_due() tells it).
// append(.., durable) hands the fdatasync to a background thread: a disk flush takes milliseconds to tens
// of milliseconds and the streaming loop must not stall for it (at 115200 baud 1 ms is 11 bytes of line).
// A journal that lags the wire by one flush is safe: resume then restarts earlier, never later.
// sync() and the destructor flush synchronously (end records).
// A new journal is created with its job record fsynced and its folder fsynced; a resumed job reopens
// the same journal and appends.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <filesystem>
#include <memory>
#include <string>

#include "dnc/journal/journal_record.h"

namespace dnc {

class JournalWriter {
 public:
  using Clock = std::chrono::steady_clock;

  /// Creates (or replaces) `path` holding `job` and its first segment, written atomically and fsynced.
  /// Throws RuntimeError naming the path if it cannot; the caller checks beforehand that no unfinished job
  /// lives there (require_free_for_new_job in journal_reader.h).
  static std::unique_ptr<JournalWriter> create(const std::filesystem::path& path, const JobRecord& job, const SegmentRecord& first);
  /// Opens an existing journal for appending (resume). Throws RuntimeError naming the path.
  static std::unique_ptr<JournalWriter> append_to(const std::filesystem::path& path);

  JournalWriter(JournalWriter&&) = delete;
  JournalWriter& operator=(JournalWriter&&) = delete;
  JournalWriter(const JournalWriter&) = delete;
  ~JournalWriter();

  /// Appends one encoded record; `durable` asks the background thread to fsync it now. Throws RuntimeError
  /// on a failed write or a failed earlier background fsync.
  void append(const std::string& encoded_record, bool durable);
  /// True when the last fsync was a second or more ago and something was appended since.
  bool sync_due(Clock::time_point now) const;
  /// fsyncs what was appended, before returning.
  void sync();
  const std::filesystem::path& path() const { return path_; }

 private:
  void sync_loop();
  std::filesystem::path path_;
  int fd_ = -1;
  bool dirty_ = false;
  Clock::time_point last_sync_ = Clock::now();
  std::mutex mutex_;
  std::condition_variable wake_;
  bool sync_requested_ = false;
  bool stopping_ = false;
  int sync_errno_ = 0;
  std::thread syncer_;

 public:
  JournalWriter(std::filesystem::path path, int fd);  // use create() / append_to()
};

}  // namespace dnc
