#include "simulator/controller/receive_buffer.h"

#include <algorithm>

#include "common/error.h"

namespace simulator {

ReceiveBuffer::ReceiveBuffer(const ReceiveBufferConfig& config) : config_(config) {
  if (config_.capacity_bytes < 16)
    throw common::InputError("receive buffer: size_bytes " + std::to_string(config_.capacity_bytes) +
                             " is too small (at least 16)");
  if (config_.xoff_free_below_bytes == 0 || config_.xoff_free_below_bytes >= config_.capacity_bytes)
    throw common::InputError("receive buffer: xoff_free_below_bytes must be in 1..size_bytes-1");
  if (config_.xon_free_above_bytes < config_.xoff_free_below_bytes ||
      config_.xon_free_above_bytes >= config_.capacity_bytes)
    throw common::InputError("receive buffer: xon_free_above_bytes must be in xoff_free_below_bytes..size_bytes-1");
  ring_.resize(config_.capacity_bytes);
}

bool ReceiveBuffer::push(char byte, double arrived_s) {
  if (xoff_sent_ && arrived_s < xoff_left_s_) {
    ++before_xoff_left_total_;
  } else if (xoff_sent_) {
    ++after_xoff_run_;
    ++after_xoff_total_;
    after_xoff_max_ = std::max(after_xoff_max_, after_xoff_run_);
  }
  if (size_ == config_.capacity_bytes) return false;
  ring_[(head_ + size_) % config_.capacity_bytes] = byte;
  ++size_;
  max_level_ = std::max(max_level_, size_);
  if (byte == '\n') ++complete_blocks_;
  return true;
}

FlowRequest ReceiveBuffer::flow_request(double now_s) {
  if (!xoff_sent_ && (hold_ || free_bytes() < config_.xoff_free_below_bytes)) {
    xoff_sent_ = true;
    xoff_left_s_ = now_s;
    after_xoff_run_ = 0;
    ++xoff_count_;
    return FlowRequest::SendXoff;
  }
  if (xoff_sent_ && !hold_ && free_bytes() > config_.xon_free_above_bytes) {
    xoff_sent_ = false;
    return FlowRequest::SendXon;
  }
  return FlowRequest::None;
}

std::size_t ReceiveBuffer::bytes_until_xoff() const {
  if (xoff_sent_ || hold_ || free_bytes() < config_.xoff_free_below_bytes) return 0;
  // After this many more bytes, free < xoff_free_below holds.
  return free_bytes() - config_.xoff_free_below_bytes + 1;
}

std::optional<std::string> ReceiveBuffer::take_block() {
  if (complete_blocks_ == 0) return std::nullopt;
  std::string block;
  while (size_ > 0) {
    const char c = ring_[head_];
    head_ = (head_ + 1) % config_.capacity_bytes;
    --size_;
    if (c == '\n') break;
    block.push_back(c);
  }
  --complete_blocks_;
  return block;
}

std::vector<std::string> ReceiveBuffer::peek_blocks(std::size_t skip, std::size_t max_blocks) const {
  std::vector<std::string> blocks;
  if (skip >= complete_blocks_) return blocks;
  const std::size_t wanted = std::min(max_blocks, complete_blocks_ - skip);
  std::size_t seen = 0;  // whole blocks passed so far
  std::string block;
  for (std::size_t i = 0, at = head_; i < size_ && blocks.size() < wanted;
       ++i, at = (at + 1) % config_.capacity_bytes) {
    const char c = ring_[at];
    if (c == '\n') {
      if (seen++ >= skip) blocks.push_back(std::move(block));
      block.clear();
    } else if (seen >= skip) {
      block.push_back(c);
    }
  }
  return blocks;
}

void ReceiveBuffer::clear() {
  head_ = 0;
  size_ = 0;
  complete_blocks_ = 0;
}

}  // namespace simulator
