#pragma once
// The two halves of run_stream, for a caller that runs many sends on its own event loop (the shop service):
//
//   std::unique_ptr<StreamParts> parts = prepare_stream(request);  // blocking: check, open the port, journal
//   start_stream(std::move(parts), strand, [](const StreamOutcome& o) { ... });  // the send, on that loop
//
// run_stream(request) is exactly these two on an io_context of its own, run by the calling thread at
// streaming priority (streaming_priority.h).
#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange without it

#include <boost/asio/any_io_executor.hpp>

#include <functional>
#include <memory>

#include "dnc/stream/stream_request.h"

namespace dnc {

struct StreamParts;  // stream_job.h

/// Checks the program (--check strict: all of it), opens the port exclusively and starts the journal
/// (a new one, or a segment appended for a resume). Throws InputError/RuntimeError as run_stream does;
/// nothing has been sent when it throws.
std::unique_ptr<StreamParts> prepare_stream(const StreamRequest& request);

/// Starts the send on `executor` and returns at once. With several threads running the loop, give each
/// send a strand of its own. `done` runs on the executor with the outcome, once the journal is closed out.
void start_stream(std::unique_ptr<StreamParts> parts, const boost::asio::any_io_executor& executor,
                  std::function<void(const StreamOutcome&)> done);

}  // namespace dnc
