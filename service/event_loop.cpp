#include "service/event_loop.h"

#include <boost/asio/executor_work_guard.hpp>

#include <algorithm>

#include "common/thread_limit.h"
#include "dnc/stream/streaming_priority.h"

namespace service {
namespace {

constexpr std::size_t kMachinesPerLoopThread = 16;

}  // namespace

unsigned loop_threads_for(std::size_t machines) {
  const std::size_t wanted = std::max<std::size_t>(1, (machines + kMachinesPerLoopThread - 1) / kMachinesPerLoopThread);
  return static_cast<unsigned>(std::min<std::size_t>(wanted, common::machine_cores()));
}

EventLoop::EventLoop(unsigned loop_threads)
    : threads_(loop_threads > 0 ? loop_threads : loop_threads_for(1)),
      keep_running_(boost::asio::make_work_guard(io_)),
      work_(common::machine_cores()) {
  for (unsigned i = 0; i < threads_; ++i) {
    loop_threads_.emplace_back([this] {
      const dnc::StreamingPriority priority;  // the XOFF reaction of every machine hangs on these threads
      io_.run();
    });
  }
}

EventLoop::~EventLoop() { stop(); }

void EventLoop::stop() {
  keep_running_.reset();
  io_.stop();
  for (std::thread& t : loop_threads_) t.join();
  loop_threads_.clear();
  work_.stop();
  work_.join();
}

}  // namespace service
