#include "dnc/journal/journal_writer.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>

#include <spdlog/spdlog.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace dnc {
namespace {

// The reservation is kept at least kReserveLow ahead of the end, topped up by kReserveChunk (halved down to
// kReserveLeast when the disk or a size limit allows no more): about 250 and 60 records.
constexpr std::uint64_t kReserveChunk = 64 * 1024, kReserveLow = 16 * 1024, kReserveLeast = 512;

// The process's file size limit (ulimit -f): fallocate reserves past it, but no write there would succeed.
std::uint64_t file_size_limit() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
    return std::numeric_limits<std::uint64_t>::max();
  return limit.rlim_cur;
}

}  // namespace

std::unique_ptr<JournalWriter> JournalWriter::create(const std::filesystem::path& path, const JobRecord& job,
                                                     const SegmentRecord& first) {
  // Written whole to a temporary file and renamed in: a journal never lacks its job or first segment.
  common::write_file_atomically(path, encode(job) + encode(first));
  return append_to(path);
}

std::unique_ptr<JournalWriter> JournalWriter::append_to(const std::filesystem::path& path,
                                                        std::uint64_t torn_tail_bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) {
    throw common::RuntimeError(path.string() + ": journal open failed (" + std::strerror(errno) + ")");
  }
  if (torn_tail_bytes > 0) {
    struct stat st {};
    const bool cut = ::fstat(fd, &st) == 0 && static_cast<std::uint64_t>(st.st_size) >= torn_tail_bytes &&
                     ::ftruncate(fd, st.st_size - static_cast<off_t>(torn_tail_bytes)) == 0 && ::fsync(fd) == 0;
    if (!cut) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw common::RuntimeError(path.string() + ": cannot cut the torn last record off (" + why + ")");
    }
  }
  return std::make_unique<JournalWriter>(path, fd);
}

JournalWriter::JournalWriter(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {
  struct stat st {};
  if (::fstat(fd_, &st) == 0) queued_end_ = reserved_end_ = static_cast<std::uint64_t>(st.st_size);
  reserve_ahead();  // before the first block is sent
  writer_ = std::thread([this] { writer_loop(); });
}

std::uint64_t JournalWriter::room_bytes() const {
  std::lock_guard lock(mutex_);
  if (!can_reserve_) return std::numeric_limits<std::uint64_t>::max();
  return reserved_end_ > queued_end_ ? reserved_end_ - queued_end_ : 0;
}

void JournalWriter::reserve_ahead() {
  std::uint64_t from = 0, want = 0;
  {
    std::lock_guard lock(mutex_);
    if (!can_reserve_ || reserved_end_ >= queued_end_ + kReserveLow) return;
    from = std::max(reserved_end_, queued_end_);
    want = queued_end_ + kReserveChunk - from;
  }
  const std::uint64_t limit = file_size_limit();
  if (from >= limit) return;
  want = std::min(want, limit - from);
  for (std::uint64_t length = want; length > 0; length = length > kReserveLeast ? length / 2 : 0) {
    if (::fallocate(fd_, FALLOC_FL_KEEP_SIZE, static_cast<off_t>(from), static_cast<off_t>(length)) == 0) {
      std::lock_guard lock(mutex_);
      reserved_end_ = std::max(reserved_end_, from + length);
      return;
    }
    if (errno == EOPNOTSUPP || errno == ENOSYS) {
      spdlog::warn(
          "{}: the file system cannot reserve journal space: a full disk would be found only when a "
          "record fails",
          path_.string());
      std::lock_guard lock(mutex_);
      can_reserve_ = false;
      return;
    }
    if (errno != ENOSPC && errno != EFBIG && errno != EINTR) return;  // kept as it is: room tells the streamer
  }
}

JournalWriter::~JournalWriter() {
  try {
    sync();
  } catch (const std::exception&) {
    // Reported by the last sync() a caller made; a destructor cannot throw.
  }
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  writer_.join();
  ::close(fd_);
}

void JournalWriter::fail_with(int err, const char* what) const {
  throw common::RuntimeError(path_.string() + ": journal " + what + " failed (" + std::strerror(err) + ")");
}

void JournalWriter::append(std::string encoded_record, bool durable) {
  {
    std::lock_guard lock(mutex_);
    if (errno_ != 0) fail_with(errno_, failed_op_);
    queued_end_ += encoded_record.size();
    queue_.push_back(std::move(encoded_record));
    sync_wanted_ = sync_wanted_ || durable;
  }
  wake_.notify_one();
}

void JournalWriter::sync() {
  std::unique_lock lock(mutex_);
  sync_wanted_ = true;
  wake_.notify_one();
  idle_.wait(lock, [this] { return (queue_.empty() && !sync_wanted_ && !busy_) || errno_ != 0; });
  if (errno_ != 0) fail_with(errno_, failed_op_);
}

int JournalWriter::write_all(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

void JournalWriter::writer_loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return !queue_.empty() || sync_wanted_ || stopping_; });
    if (queue_.empty() && !sync_wanted_ && stopping_) return;
    std::string batch;
    while (!queue_.empty()) {
      batch += queue_.front();
      queue_.pop_front();
    }
    const bool sync_now = sync_wanted_;
    sync_wanted_ = false;
    busy_ = true;
    lock.unlock();
    const char* op = "write";
    int err = write_all(batch);
    if (err == 0 && sync_now && ::fdatasync(fd_) != 0) {
      err = errno;
      op = "fsync";
    }
    if (err == 0) reserve_ahead();
    lock.lock();
    busy_ = false;
    if (err != 0 && errno_ == 0) {
      errno_ = err;
      failed_op_ = op;
    }
    idle_.notify_all();
  }
}

}  // namespace dnc
