#pragma once
// JournalWriter: appends records to a job journal (O_APPEND) and makes them durable (fdatasync) when asked,
// at every resume point and at least once a second (the streamer decides; sync_due() tells it).
// A new journal is created with its job record fsynced and its folder fsynced; a resumed job reopens
// the same journal and appends.
#include <chrono>
#include <filesystem>
#include <string>

#include "dnc/journal/journal_record.h"

namespace dnc {

class JournalWriter {
 public:
  using Clock = std::chrono::steady_clock;

  /// Creates (or replaces) `path` holding `job` and its first segment, written atomically and fsynced.
  /// Throws RuntimeError naming the path if it cannot; the caller checks beforehand that no unfinished job
  /// lives there (require_free_for_new_job in journal_reader.h).
  static JournalWriter create(const std::filesystem::path& path, const JobRecord& job, const SegmentRecord& first);
  /// Opens an existing journal for appending (resume). Throws RuntimeError naming the path.
  static JournalWriter append_to(const std::filesystem::path& path);

  JournalWriter(JournalWriter&& other) noexcept;
  JournalWriter& operator=(JournalWriter&&) = delete;
  JournalWriter(const JournalWriter&) = delete;
  ~JournalWriter();

  /// Appends one encoded record; `durable` fsyncs it before returning. Throws RuntimeError on failure.
  void append(const std::string& encoded_record, bool durable);
  /// True when the last fsync was a second or more ago and something was appended since.
  bool sync_due(Clock::time_point now) const;
  /// fsyncs what was appended.
  void sync();
  const std::filesystem::path& path() const { return path_; }

 private:
  JournalWriter(std::filesystem::path path, int fd);
  std::filesystem::path path_;
  int fd_ = -1;
  bool dirty_ = false;
  Clock::time_point last_sync_ = Clock::now();
};

}  // namespace dnc
