#pragma once
// Files whose loss would lose a job (programs, reports, journals' snapshots) are written to a
// temporary name beside the target, fsynced, renamed over the target, and the folder is fsynced, so a crash
// leaves either the old file or the new one, never half of one.
#include <filesystem>
#include <string>
#include <string_view>

namespace common {

/// Writes `content` to `path` atomically (write, fsync, rename, fsync dir). Throws RuntimeError naming the
/// path on any failure; the temporary file is removed then.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Streams a large file to `path` atomically: write() appends, commit() fsyncs and renames. If the object is
/// destroyed without commit() (an exception unwound it), the temporary file is removed and `path` untouched.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view bytes);
  void commit();
  const std::filesystem::path& path() const { return path_; }
  std::size_t bytes_written() const { return bytes_written_; }

 private:
  void flush_buffer();
  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  int fd_ = -1;
  std::string buffer_;
  std::size_t bytes_written_ = 0;
  bool committed_ = false;
};

/// Reads a whole file; throws InputError("<path>: <reason>") when it is missing or unreadable.
std::string read_file(const std::filesystem::path& path);

/// fsyncs the folder that holds `path` so a rename in it is durable.
void fsync_parent_dir(const std::filesystem::path& path);

}  // namespace common
