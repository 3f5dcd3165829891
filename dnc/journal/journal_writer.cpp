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

JournalWriter::JournalWriter(std::filesystem::path path, int fd)
    : path_(std::move(path)), fd_(fd), syncer_([this] { sync_loop(); }) {}

JournalWriter::~JournalWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  syncer_.join();
  ::fdatasync(fd_);
  ::close(fd_);
}

void JournalWriter::sync_loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return sync_requested_ || stopping_; });
    if (stopping_) return;
    sync_requested_ = false;
    lock.unlock();
    const int result = ::fdatasync(fd_);
    const int err = errno;
    lock.lock();
    if (result != 0) sync_errno_ = err;
  }
}

std::unique_ptr<JournalWriter> JournalWriter::create(const std::filesystem::path& path, const JobRecord& job,
                                   const SegmentRecord& first) {
  // Written whole to a temporary file and renamed in: a journal never lacks its job or first segment.
  common::write_file_atomically(path, encode(job) + encode(first));
  return append_to(path);
}

std::unique_ptr<JournalWriter> JournalWriter::append_to(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) fail(path, "open");
  return std::make_unique<JournalWriter>(path, fd);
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
  if (!durable) return;
  {
    std::lock_guard lock(mutex_);
    if (sync_errno_ != 0) {
      errno = sync_errno_;
      fail(path_, "fsync");
    }
    sync_requested_ = true;
  }
  wake_.notify_one();
  dirty_ = false;
  last_sync_ = Clock::now();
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
