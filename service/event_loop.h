#pragma once
// EventLoop: the service's one Boost.Asio event loop and the pool that keeps blocking work off it.
//
//   loop  (io_context, `loop_threads` threads at streaming priority): every machine's send (a strand each),
//          the HTTP connections, the machines' timers. Its handlers never wait on a disk or a long computation.
//   work  (thread_pool, one thread per core): checking an uploaded program, setting up a send (its check, the
//          port, the journal), the job store's writes, planning an uploaded mesh, choosing a restart point.
//
// The loop's threads sleep in epoll between events; a send at 38400 baud wakes them a few hundred times a
// second, and one thread carries 16 such machines at under 20 % of a core (bench serve). A second thread
// on the same loop costs more in wake-ups than it saves below that, and past it one thread's queue delays
// a machine's XOFF reaction, so loop_threads_for() gives one thread per 16 machines, at most one per core.
#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange without it

#include <boost/asio/io_context.hpp>
#include <boost/asio/thread_pool.hpp>

#include <optional>
#include <thread>
#include <vector>

namespace service {

/// One loop thread per 16 machines, at least one, at most one per core.
unsigned loop_threads_for(std::size_t machines);

class EventLoop {
 public:
  /// `loop_threads` 0: loop_threads_for(1).
  explicit EventLoop(unsigned loop_threads = 0);
  ~EventLoop();  // stop()
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  boost::asio::io_context& loop() { return io_; }
  boost::asio::thread_pool& work() { return work_; }
  unsigned threads() const { return threads_; }  // the loop's

  /// Ends the loop and the pool: what is queued on them is dropped, every thread joined. Idempotent.
  void stop();

 private:
  unsigned threads_;
  boost::asio::io_context io_;
  std::optional<boost::asio::executor_work_guard<boost::asio::io_context::executor_type>> keep_running_;
  boost::asio::thread_pool work_;
  std::vector<std::thread> loop_threads_;
};

}  // namespace service
