#pragma once
// ProgressJournal: a send's records in its journal. A progress record at every resume point, after every
// block that ends kRecordEveryBytes or more past the last record, and at least once a second while something
// moves, each fsynced (a streamer killed outright then loses at most that much progress: a resume cuts again
// at most a reload buffer plus those bytes); at the end a last progress record and the end record, on
// disk before the send reports how it ended (resume reads them back, journal_reader.h).
#include <chrono>
#include <cstdint>
#include <string>

#include "dnc/journal/journal_writer.h"
#include "dnc/stream/send_ledger.h"

namespace dnc {

/// Program bytes between two progress records at most (and one block): what a crash may cost a resume.
inline constexpr std::uintmax_t kRecordEveryBytes = 1024;

class ProgressJournal {
 public:
  using Clock = std::chrono::steady_clock;

  /// Appends to `journal` (kept by reference) for segment `segment` of the job.
  ProgressJournal(JournalWriter& journal, int segment);

  /// Appends a progress record of `ledger`, `elapsed_s` into the send; `durable`: fsynced.
  void record(const SendLedger& ledger, double elapsed_s, bool durable);
  /// True when a second has passed since the last durable record and something has moved since the last one.
  bool due(const SendLedger& ledger, Clock::time_point now) const;
  /// True when kRecordEveryBytes or more have been written since the last record (asked after each block).
  bool due_by_bytes(const SendLedger& ledger) const;
  /// True while the journal has disk reserved for the records of one more block and for the send's end
  /// (JournalWriter::room_bytes): the write-ahead rule, asked before every block.
  bool has_room() const;
  /// The last progress record and the end record, synced. Throws what the journal throws.
  void close(const SendLedger& ledger, double elapsed_s, bool completed, const std::string& reason);

 private:
  JournalWriter& journal_;
  int segment_;
  Clock::time_point last_durable_{};
  std::uintmax_t mark_ = 0;          // written + drained at the last record
  std::uintmax_t written_mark_ = 0;  // written at the last record
};

}  // namespace dnc
