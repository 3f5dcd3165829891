#pragma once
// SendLedger: a send's accounting, apart from its I/O. What has been written to the line and what has
// drained from our side (the modelled wire and the kernel's queue), block by block, and from that the block
// the control may be executing: the one holding the byte a whole reload buffer behind the drained one (the
// control cannot be earlier, so resume restarts there).
//
//   written ─────────────────────────────────────────────┐
//   drained ───────────────────────────┐                 │   pending: blocks written, not yet drained
//   oldest  ───────────┐ (drained - buffer)              │   in buffer: drained within the last buffer
//          [ ... done ][ in buffer      ][ pending        ]
#include <cstddef>
#include <cstdint>
#include <deque>

namespace dnc {

class SendLedger {
 public:
  /// `control_buffer_bytes`: the control's reload buffer (the machine profile's buffer_size_bytes).
  explicit SendLedger(std::uintmax_t control_buffer_bytes);

  /// `bytes` more were handed to the line.
  void on_written(std::size_t bytes);
  /// The last byte of program block `line` has just been written (after on_written of those bytes);
  /// `resume_point`: the block carries a resume mark.
  void on_block_written(std::size_t line, bool resume_point);
  /// `queued_bytes` of what was written are still on our side: the rest has drained.
  void set_queued(std::uintmax_t queued_bytes);
  /// Everything written has drained (the control has it).
  void set_all_drained();

  std::uintmax_t written_bytes() const { return written_; }
  std::uintmax_t drained_bytes() const { return drained_; }
  bool all_drained() const { return drained_ == written_; }
  std::size_t last_line_written() const { return last_line_written_; }  // 0: none yet
  std::size_t last_line_drained() const { return last_line_drained_; }  // 0: none yet
  std::size_t blocks_written() const { return blocks_written_; }
  std::size_t resume_point() const { return resume_point_; }  // last resume mark written, 0: none
  /// The block holding the byte a whole buffer behind the drained one (0 before any block has drained).
  std::size_t executing_line() const;

  /// Bytes a second written since the last call, `dt_s` ago, smoothed over calls (the progress display's).
  double smoothed_rate(double dt_s);

 private:
  struct BlockEnd {
    std::uintmax_t end_byte;
    std::size_t line;
  };
  void move_drained_blocks();

  std::uintmax_t buffer_bytes_;
  std::deque<BlockEnd> pending_;    // written, not yet drained
  std::deque<BlockEnd> in_buffer_;  // drained within the last buffer's worth of bytes
  std::uintmax_t written_ = 0;
  std::uintmax_t drained_ = 0;
  std::size_t last_line_written_ = 0;
  std::size_t last_line_drained_ = 0;
  std::size_t blocks_written_ = 0;
  std::size_t resume_point_ = 0;
  double recent_rate_ = 0;
  std::uintmax_t rate_mark_ = 0;
};

}  // namespace dnc
