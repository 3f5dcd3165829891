#include "dnc/resume/reentry_preamble.h"

#include "common/error.h"
#include "engine/gcode/number_format.h"

namespace dnc {
namespace {

// modal_words() ends with the motion word and F: drop the motion word (the plunge leaves G1 in force and
// step 7 restores the program's motion).
std::string modal_line_without_motion(const engine::ModalState& state) {
  std::string words = state.modal_words();
  for (const char* motion : {" G0", " G1", " G2", " G3"}) {
    const std::string word = motion;
    for (std::size_t at = words.find(word); at != std::string::npos; at = words.find(word, at + 1)) {
      const std::size_t end = at + word.size();
      if (end == words.size() || words[end] == ' ') {
        words.erase(at, word.size());
        return words;
      }
    }
  }
  return words;
}

}  // namespace

std::vector<std::string> reentry_preamble(const ReentryInput& input, const common::MachineProfile& machine) {
  const engine::ModalState& s = input.state_before;
  const bool arc = s.motion == engine::MotionMode::ArcCw || s.motion == engine::MotionMode::ArcCcw;
  if (arc && !input.restart_has_motion_word) {
    throw common::InputError(
        "the restart line continues a modal G2/G3 arc without its own G word: "
        "choose another line with --from-block");
  }
  const int d = machine.decimals;
  const auto& p = s.position_tip_mm;
  std::vector<std::string> lines = input.header_lines;
  if (!machine.safe_start_block.empty()) lines.push_back(machine.safe_start_block);
  lines.push_back(modal_line_without_motion(s));
  for (std::string& r : s.r_parameter_blocks(machine.block_length_max_chars)) lines.push_back(std::move(r));
  lines.push_back("G90 G71 G94 G0 Z" + engine::format_decimal(machine.safe_z_mm, d));
  if (input.position_known) {
    lines.push_back("G0 X" + engine::format_decimal(p.x, d) + " Y" + engine::format_decimal(p.y, d));
    lines.push_back("G1 Z" + engine::format_decimal(p.z, d) + " F" +
                    engine::format_decimal(machine.plunge_feed_mm_per_min, 1));
  }
  std::string restore;
  if (s.distance == engine::DistanceMode::Incremental) restore += " G91";
  if (s.units == engine::UnitsMode::Inch) restore += " G70";
  if (s.units == engine::UnitsMode::InchAll) restore += " G700";
  if (s.units == engine::UnitsMode::MetricAll) restore += " G710";
  if (s.feed_mode == engine::FeedMode::PerRevolution) restore += " G95";
  // The plunge leaves G1 in force, a retract alone G0: put the program's motion back where it differs.
  if (s.motion == engine::MotionMode::Rapid && input.position_known) restore += " G0";
  if (s.motion == engine::MotionMode::Linear && !input.position_known) restore += " G1";
  if (s.feed > 0) restore += " F" + engine::format_decimal(s.feed, 3);
  if (!restore.empty()) lines.push_back(restore.substr(1));
  return lines;
}

}  // namespace dnc
