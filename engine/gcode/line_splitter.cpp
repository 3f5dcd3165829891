#include "engine/gcode/line_splitter.h"

namespace engine {

bool LineSplitter::push(char byte) {
  const std::size_t offset = bytes_seen_++;
  if (!pending_started_) {
    pending_started_ = true;
    pending_offset_ = offset;
  }
  if (byte == '\n') {
    complete_line();
    return true;
  }
  if (static_cast<unsigned char>(byte) < 0x20) return false;  // leader/trailer, CR, XON/XOFF, EOT
  ++pending_length_;
  if (pending_.size() < keep_chars_) pending_.push_back(byte);
  return false;
}

bool LineSplitter::finish() {
  if (!pending_started_ || (pending_length_ == 0 && pending_.empty())) {
    pending_started_ = false;
    return false;
  }
  complete_line();
  return true;
}

void LineSplitter::complete_line() {
  line_.swap(pending_);
  pending_.clear();
  line_length_ = pending_length_;
  pending_length_ = 0;
  line_offset_ = pending_offset_;
  pending_started_ = false;
  ++line_number_;
}

}  // namespace engine
