#pragma once
// StreamingPriority: the calling thread streams at a higher priority for as long as this object lives.
// The streamer's reaction to XOFF and its pacing both hang on wake-up latency (at 115200 baud 24 bytes in
// flight last 2 ms, and a byte 87 us): on a busy PC a normal thread oversleeps by milliseconds. So the
// thread asks for SCHED_FIFO priority 10 when it may (root, CAP_SYS_NICE or RLIMIT_RTPRIO; the loop sleeps
// between writes and the kernel's RT throttling bounds it anyway), else nice -10, and gives it back after.
#include <sched.h>

namespace dnc {

class StreamingPriority {
 public:
  StreamingPriority();
  ~StreamingPriority();
  StreamingPriority(const StreamingPriority&) = delete;
  StreamingPriority& operator=(const StreamingPriority&) = delete;

 private:
  int nice_before_;
  int policy_before_ = SCHED_OTHER;
  sched_param param_before_{};
  bool realtime_ = false;
  bool niced_ = false;
};

}  // namespace dnc
