#pragma once
// LookAhead: the blocks the control has decoded ahead of the one it runs, so the executor can plan how fast
// a block may leave (it must still be able to brake to standstill within what it has seen). Reads the
// buffered blocks without taking them, through a copy of the interpreter that runs ahead of the real one;
// what it decoded is kept, so each block is decoded ahead once.
//
//   buffer:  [taken] [b1] [b2] ... [bk] [b(k+1)] ...
//   window:           m1   m2  ...  mk            moving blocks that arrived by the taken block's start,
//                                                 up to look_ahead_blocks, ending at a dwell, M0/M1,
//                                                 program end or a block the control would refuse
// A call's blocks are decoded where the call stands, as the control reads ahead into the subprogram.
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "engine/toolpath/motion_segment.h"
#include "simulator/controller/block_interpreter.h"
#include "simulator/controller/receive_buffer.h"

namespace simulator {

class LookAhead {
 public:
  explicit LookAhead(std::size_t depth_blocks) : depth_(depth_blocks) {}

  /// The window after the block just taken (`taken_key`: BlockOutcome::key; line `taken_line`), which
  /// `after` has just interpreted. `arrivals_s[i]` is when the buffer's block i was complete; only blocks complete by
  /// `by_s` (the taken block's start) are in the window.
  const std::vector<engine::MotionSegment>& window(const std::string& taken_key, std::size_t taken_line,
                                                   const BlockInterpreter& after, const ReceiveBuffer& buffer,
                                                   const std::deque<double>& arrivals_s, double by_s);
  /// Forgets what was decoded (the buffer was cleared: reset, abort, a new program).
  void clear() {
    ahead_.reset();
    decoded_.clear();
    moving_ = 0;
    from_buffer_ = 0;
    ended_ = false;
  }

 private:
  struct Decoded {
    std::string key;                              // BlockOutcome::key
    bool from_buffer = true;                      // a buffered line (else a block a call runs)
    std::optional<engine::MotionSegment> motion;  // a move of some length
    bool ends_path = false;                       // dwell, M0/M1, program end, refused
  };
  void restart(const BlockInterpreter& after, std::size_t taken_line);
  void decode_more(const ReceiveBuffer& buffer);
  // Adds one decoded block; false when the window is full or the path ends there.
  bool add(const BlockOutcome& o, bool from_buffer);

  std::size_t depth_;
  std::optional<BlockInterpreter> ahead_;  // state after the last decoded block
  std::size_t next_line_ = 0;              // line number of the next block to decode
  std::deque<Decoded> decoded_;
  std::size_t moving_ = 0;       // entries of decoded_ with a motion
  std::size_t from_buffer_ = 0;  // entries of decoded_ that are buffered lines
  bool ended_ = false;           // decoded_ holds an entry that ends the path
  std::vector<engine::MotionSegment> window_;
};

}  // namespace simulator
