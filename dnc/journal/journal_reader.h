#pragma once
// Reading a job journal back: the job, its last segment, the last progress of that segment, and whether the
// job completed. Reads line by line (constant memory whatever the journal's length).
// A torn last record (bytes after the last LF: power lost mid-write; or a tail of NUL bytes a file system
// may leave) is ignored and reported in torn_tail_bytes. Anything else that does not check out (a complete
// line with a bad CRC, JSON that does not parse, a record out of order) is an InputError naming file, line
// and reason.
#include <filesystem>
#include <optional>

#include "dnc/journal/journal_record.h"

namespace dnc {

struct JournalState {
  JobRecord job;
  SegmentRecord segment;                   // the last segment (the first stream, or the latest resume)
  std::optional<ProgressRecord> progress;  // its last progress record
  std::optional<EndRecord> end;            // its end record, when it got one
  int segments = 0;
  std::size_t records = 0;
  std::size_t torn_tail_bytes = 0;  // ignored bytes of a torn last record
  bool completed() const { return end && end->completed; }
};

/// Reads the journal at `path`; throws InputError "<path>: no such journal" when it is missing and
/// "<path>:<line>: corrupt journal (<reason>)" on corruption.
JournalState read_journal(const std::filesystem::path& path);

/// Throws InputError unless `path` is free for a new job: missing, or holding a completed job.
void require_free_for_new_job(const std::filesystem::path& path);

}  // namespace dnc
