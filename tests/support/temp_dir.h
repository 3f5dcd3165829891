#pragma once
// TempDir: a fresh folder under the system temp dir, removed with everything in it when the test ends.
#include <filesystem>
#include <string>

namespace test_support {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Writes `content` to <dir>/<name> and returns the full path.
  std::filesystem::path write(const std::string& name, const std::string& content) const;

 private:
  std::filesystem::path path_;
};

/// Output and exit status of a command run through /bin/sh.
struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

/// Runs `command_line` with sh -c, capturing stdout and stderr (used to test the spiraldnc executable).
CommandResult run_command(const std::string& command_line);

/// Path of the spiraldnc executable under test.
std::string spiraldnc_binary();

}  // namespace test_support
