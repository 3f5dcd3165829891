#include "dnc/stream/streaming_priority.h"

#include <pthread.h>
#include <sys/resource.h>

#include <spdlog/spdlog.h>

#include <algorithm>

namespace dnc {

StreamingPriority::StreamingPriority() : nice_before_(getpriority(PRIO_PROCESS, 0)) {
  pthread_getschedparam(pthread_self(), &policy_before_, &param_before_);
  sched_param rt{};
  rt.sched_priority = 10;
  realtime_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &rt) == 0;
  if (realtime_) return;
  niced_ = setpriority(PRIO_PROCESS, 0, std::max(-20, nice_before_ - 10)) == 0;
  spdlog::debug("streaming at {} (no permission for SCHED_FIFO)", niced_ ? "nice -10" : "normal priority");
}

StreamingPriority::~StreamingPriority() {
  if (realtime_) pthread_setschedparam(pthread_self(), policy_before_, &param_before_);
  if (niced_) setpriority(PRIO_PROCESS, 0, nice_before_);
}

}  // namespace dnc
