#include "dnc/flow/buffer_model.h"

#include <algorithm>

#include "engine/gcode/modal_state.h"
#include "engine/gcode/parser.h"
#include "engine/gcode/block_motion.h"
#include "engine/toolpath/motion_timer.h"

namespace dnc {

std::vector<TimedBlock> timed_blocks(std::string_view program, const common::MachineProfile& machine,
                                     std::size_t line_end_bytes) {
  std::vector<TimedBlock> blocks;
  // Moves are timed by the control's look-ahead, which settles a block's time a few blocks later.
  engine::MotionTimer timer(machine.dynamics, [&](std::size_t tag, double s) { blocks[tag].seconds += s; });
  const engine::DialectLimits limits = engine::dialect_limits_for(machine);
  engine::ModalState state;
  std::size_t line_number = 0;
  for (std::size_t at = 0; at < program.size();) {
    std::size_t end = program.find('\n', at);
    if (end == std::string_view::npos) end = program.size();
    std::string_view line = program.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    at = end + 1;
    blocks.push_back({line.size() + line_end_bytes, 0, false});
    const engine::ParseResult parsed = engine::parse_block(line, ++line_number, limits);
    if (!parsed.ok()) continue;
    const engine::Vec3 from = state.position_tip_mm;
    const engine::ModalState::Effect effect = state.apply(parsed.block(), limits);
    if (!effect.ok()) continue;
    blocks.back().seconds += effect.dwell_s;
    if (effect.move) {
      blocks.back().motion = true;
      timer.add(engine::block_motion(from, *effect.move, effect.exact_stop, state, machine.rapid_mm_per_min,
                                     machine.dynamics),
                blocks.size() - 1);
    }
    if (effect.dwell_s > 0 || effect.stop || effect.program_end) timer.stop();
  }
  timer.stop();
  return blocks;
}

MachineStarvation machine_time_starvation(const std::vector<TimedBlock>& blocks, double bytes_per_s,
                                          std::size_t capacity_bytes) {
  constexpr double kWaitS = 1e-9;  // rounding, not a wait
  MachineStarvation out;
  std::vector<double> cumulative(blocks.size() + 1, 0), start(blocks.size(), 0);
  for (std::size_t i = 0; i < blocks.size(); ++i)
    cumulative[i + 1] = cumulative[i] + static_cast<double>(blocks[i].bytes);
  const double capacity = static_cast<double>(capacity_bytes);
  double arrived = 0, ended = 0;
  bool moving = false;
  std::size_t freed = 0;  // blocks [0, freed) have started: their bytes have left the buffer
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    // Room for block i once the blocks before it that overfill the buffer have started.
    double room_at = 0;
    while (freed < i && cumulative[i + 1] - cumulative[freed] > capacity) room_at = start[freed++];
    arrived = std::max(arrived, room_at) + static_cast<double>(blocks[i].bytes) / bytes_per_s;
    start[i] = std::max(ended, arrived);
    if (moving && start[i] - ended > kWaitS) {
      ++out.events;
      out.total_s += start[i] - ended;
      if (out.first_block == 0) out.first_block = i + 1;
    }
    ended = start[i] + blocks[i].seconds;
    moving = moving || blocks[i].motion;
  }
  if (!blocks.empty()) out.machining_s = ended - start.front();
  return out;
}

}  // namespace dnc
