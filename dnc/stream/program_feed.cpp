#include "dnc/stream/program_feed.h"

#include <cerrno>
#include <cstring>

#include "common/error.h"

namespace dnc {
namespace {

WirePiece framing(WirePiece::Kind kind, std::string bytes) {
  WirePiece piece;
  piece.kind = kind;
  piece.bytes = std::move(bytes);
  return piece;
}

}  // namespace

std::string line_end_bytes(const common::PortProfile& port) {
  return port.line_ending == common::LineEnding::CrLf ? "\r\n" : "\n";
}

ProgramFeed::ProgramFeed(FeedSettings settings, const common::PortProfile& port, BlockChecker* checker, CheckMode mode)
    : settings_(std::move(settings)),
      port_(port),
      checker_(checker),
      mode_(mode),
      in_(settings_.program, std::ios::binary),
      line_end_(line_end_bytes(port)) {
  if (!in_) throw common::InputError(settings_.program.string() + ": cannot read (" + std::strerror(errno) + ")");
  in_.seekg(static_cast<std::streamoff>(settings_.start_offset));
  if (!in_)
    throw common::InputError(settings_.program.string() + ": cannot seek to byte " +
                             std::to_string(settings_.start_offset));
  offset_ = settings_.start_offset;
  line_ = settings_.start_line - 1;
}

std::optional<WirePiece> ProgramFeed::next() {
  while (true) {
    switch (phase_) {
      case Phase::Leader:
        phase_ = Phase::Preamble;
        if (port_.leader_bytes > 0) {
          return framing(WirePiece::Kind::Leader,
                         std::string(port_.leader_bytes, static_cast<char>(port_.leader_char)));
        }
        break;
      case Phase::Preamble:
        if (preamble_index_ < settings_.preamble.size()) {
          return framing(WirePiece::Kind::Preamble, settings_.preamble[preamble_index_++] + line_end_);
        }
        phase_ = Phase::Program;
        break;
      case Phase::Program:
        if (auto piece = next_program_line()) return piece;
        phase_ = Phase::Trailer;
        break;
      case Phase::Trailer:
        phase_ = Phase::EndOfTransmission;
        if (port_.trailer_bytes > 0) {
          return framing(WirePiece::Kind::Trailer,
                         std::string(port_.trailer_bytes, static_cast<char>(port_.leader_char)));
        }
        break;
      case Phase::EndOfTransmission:
        phase_ = Phase::Done;
        if (port_.end_of_transmission_char) {
          return framing(WirePiece::Kind::EndOfTransmission,
                         std::string(1, static_cast<char>(*port_.end_of_transmission_char)));
        }
        break;
      case Phase::Done:
        return std::nullopt;
    }
  }
}

std::optional<WirePiece> ProgramFeed::next_program_line() {
  std::streambuf* buf = in_.rdbuf();
  text_.clear();
  std::uintmax_t consumed = 0;
  bool any = false;
  for (int c = buf->sbumpc(); c != std::char_traits<char>::eof(); c = buf->sbumpc()) {
    any = true;
    ++consumed;
    if (c == '\n') break;
    if (text_.size() >= settings_.max_line_bytes) {
      throw common::InputError(settings_.program.string() + ":" + std::to_string(line_ + 1) + ": line longer than " +
                               std::to_string(settings_.max_line_bytes) + " bytes");
    }
    text_.push_back(static_cast<char>(c));
  }
  if (!any) return std::nullopt;
  if (!text_.empty() && text_.back() == '\r') text_.pop_back();
  ++line_;
  WirePiece piece;
  piece.kind = WirePiece::Kind::Program;
  piece.line = line_;
  piece.file_offset = offset_;
  offset_ += consumed;
  if (checker_) {
    BlockVerdict verdict = checker_->check(text_, line_);
    if (mode_ != CheckMode::Off) piece.check_error = std::move(verdict.error);
    piece.resume_point = verdict.resume_point;
  }
  piece.bytes.reserve(text_.size() + line_end_.size());
  piece.bytes.append(text_).append(line_end_);
  return piece;
}

}  // namespace dnc
