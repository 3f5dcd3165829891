#include "dnc/journal/journal_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/atomic_file.h"
#include "common/error.h"

namespace dnc {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what) {
  throw common::RuntimeError(path.string() + ": journal " + what + " failed (" + std::strerror(errno) + ")");
}

}  // namespace

JournalWriter::JournalWriter(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {}

JournalWriter::JournalWriter(JournalWriter&& other) noexcept
    : path_(std::move(other.path_)), fd_(other.fd_), dirty_(other.dirty_), last_sync_(other.last_sync_) {
  other.fd_ = -1;
}

JournalWriter::~JournalWriter() {
  if (fd_ < 0) return;
  if (dirty_) ::fdatasync(fd_);
  ::close(fd_);
}

JournalWriter JournalWriter::create(const std::filesystem::path& path, const JobRecord& job,
                                   const SegmentRecord& first) {
  // Written whole to a temporary file and renamed in: a journal never lacks its job or first segment.
  common::write_file_atomically(path, encode(job) + encode(first));
  return append_to(path);
}

JournalWriter JournalWriter::append_to(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) fail(path, "open");
  return JournalWriter(path, fd);
}

void JournalWriter::append(const std::string& encoded_record, bool durable) {
  std::size_t done = 0;
  while (done < encoded_record.size()) {
    const ssize_t n = ::write(fd_, encoded_record.data() + done, encoded_record.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path_, "write");
    }
    done += static_cast<std::size_t>(n);
  }
  dirty_ = true;
  if (durable) sync();
}

bool JournalWriter::sync_due(Clock::time_point now) const {
  return dirty_ && now - last_sync_ >= std::chrono::seconds(1);
}

void JournalWriter::sync() {
  if (::fdatasync(fd_) != 0) fail(path_, "fsync");
  dirty_ = false;
  last_sync_ = Clock::now();
}

}  // namespace dnc
