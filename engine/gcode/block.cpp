#include "engine/gcode/block.h"

#include <charconv>

namespace engine {

bool Block::has_words() const {
  if (kind != BlockKind::Normal) return false;
  for (const auto& w : g) {
    if (w) return true;
  }
  for (const auto& w : m) {
    if (w) return true;
  }
  return n || non_modal || x || y || z || i || j || k || cr || f || s || t || d || adis || adispos || acceleration ||
         exact_stop_once || message || call || p || subprogram_return || !r_assignments.empty() || !expressions.empty();
}

bool Block::has_expression(RealAddress address) const {
  for (const auto& [a, w] : expressions)
    if (a == address) return true;
  return false;
}

bool Block::has_axis_words() const {
  return x || y || z || has_expression(RealAddress::X) || has_expression(RealAddress::Y) ||
         has_expression(RealAddress::Z);
}

Word<double>& Block::real_word(RealAddress address) {
  switch (address) {
    case RealAddress::X:
      return x;
    case RealAddress::Y:
      return y;
    case RealAddress::Z:
      return z;
    case RealAddress::I:
      return i;
    case RealAddress::J:
      return j;
    case RealAddress::K:
      return k;
    case RealAddress::CR:
      return cr;
    case RealAddress::F:
      return f;
    case RealAddress::S:
      return s;
    case RealAddress::ADIS:
      return adis;
    default:
      return adispos;
  }
}

long resume_index_of_comment(const std::string& comment) {
  static constexpr std::string_view kTag = "RESUME ";
  if (comment.size() <= kTag.size() || comment.compare(0, kTag.size(), kTag) != 0) return -1;
  long k = -1;
  const char* first = comment.data() + kTag.size();
  const char* last = comment.data() + comment.size();
  const auto [ptr, ec] = std::from_chars(first, last, k);
  if (ec != std::errc() || ptr != last || k < 0) return -1;
  return k;
}

}  // namespace engine
