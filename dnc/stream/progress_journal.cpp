#include "dnc/stream/progress_journal.h"

#include "dnc/journal/journal_record.h"

namespace dnc {
namespace {

// A progress record is about 200 bytes and an end record about as long: room for a block's record, the last
// progress record and the end record, with a margin.
constexpr std::uint64_t kRoomForNextBlock = 2048;

}  // namespace

ProgressJournal::ProgressJournal(JournalWriter& journal, int segment) : journal_(journal), segment_(segment) {}

void ProgressJournal::record(const SendLedger& ledger, double elapsed_s, bool durable) {
  ProgressRecord p;
  p.segment = segment_;
  p.written_bytes = ledger.written_bytes();
  p.written_block = ledger.last_line_written();
  p.drained_bytes = ledger.drained_bytes();
  p.drained_block = ledger.last_line_drained();
  p.resume_point = ledger.resume_point();
  p.elapsed_s = elapsed_s;
  journal_.append(encode(p), durable);
  if (durable) last_durable_ = Clock::now();
  mark_ = ledger.drained_bytes() + ledger.written_bytes();
  written_mark_ = ledger.written_bytes();
}

bool ProgressJournal::due_by_bytes(const SendLedger& ledger) const {
  return ledger.written_bytes() - written_mark_ >= kRecordEveryBytes;
}

bool ProgressJournal::due(const SendLedger& ledger, Clock::time_point now) const {
  return now - last_durable_ >= std::chrono::seconds(1) && ledger.drained_bytes() + ledger.written_bytes() != mark_;
}

bool ProgressJournal::has_room() const { return journal_.room_bytes() >= kRoomForNextBlock; }

void ProgressJournal::close(const SendLedger& ledger, double elapsed_s, bool completed, const std::string& reason) {
  record(ledger, elapsed_s, false);
  EndRecord end;
  end.segment = segment_;
  end.completed = completed;
  end.reason = reason;
  end.written_bytes = ledger.written_bytes();
  end.written_block = ledger.last_line_written();
  journal_.append(encode(end), true);
  journal_.sync();  // the end record is on disk before the job reports its ending
}

}  // namespace dnc
