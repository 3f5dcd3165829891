#pragma once
// The two kinds of failure a user can see, each with its exit status (README "Exit status").
//   InputError   -> exit 2: bad usage or bad input (a file, a flag, a profile value, a program line).
//   RuntimeError -> exit 1: the job failed while running (line lost, controller alarm, write error).
// The message is one line naming what was wrong; main() prints it as "spiraldnc: <message>".
#include <stdexcept>
#include <string>

namespace common {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitInput = 2;

/// Bad usage or bad input; exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A failure while running a job; exit status 1.
class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& message) : std::runtime_error(message) {}
};

/// A command of the contract that is not built yet; exit status 2.
class NotBuiltError : public InputError {
 public:
  explicit NotBuiltError(const std::string& command)
      : InputError("'" + command + "' is not built yet in this version") {}
};

}  // namespace common
