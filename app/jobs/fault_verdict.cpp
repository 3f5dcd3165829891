#include "app/jobs/fault_verdict.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

namespace app {
namespace {

constexpr double kSameMm = 1e-3;  // the program's 3 decimals

bool same_point(const engine::Vec3& a, const engine::Vec3& b) {
  return std::abs(a.x - b.x) <= kSameMm && std::abs(a.y - b.y) <= kSameMm && std::abs(a.z - b.z) <= kSameMm;
}

std::string point_text(const engine::Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", p.x, p.y, p.z);
  return text;
}

// A line's moves as one group (a call runs several): its end point is the group's last row.
struct LineGroup {
  std::size_t line = 0;
  engine::Vec3 end_mm;
};

std::vector<LineGroup> program_groups(const ExecutedSend& send) {
  std::vector<LineGroup> groups;
  for (const TraceRow& row : send.rows) {
    if (row.block <= send.preamble_lines) continue;
    const std::size_t line = row.block - send.preamble_lines - 1 + send.restart_line;
    if (groups.empty() || groups.back().line != line) groups.push_back({line, row.tip_mm});
    groups.back().end_mm = row.tip_mm;
  }
  return groups;
}

// The re-entry moves of a resumed send: a rapid straight up to the safe height from where the tool stood,
// then (when the position is known) a rapid over the restart point and a vertical plunge at feed. Returns
// why they are not, or "".
std::string reentry_fault(const ExecutedSend& send, double safe_z_mm) {
  std::vector<TraceRow> pre;
  for (const TraceRow& row : send.rows)
    if (row.block <= send.preamble_lines) pre.push_back(row);
  if (send.rows.empty()) return "";  // cut off before anything moved: no re-entry happened
  if (pre.empty()) return "no retract before the program's moves";
  const TraceRow& first = pre.front();
  if (first.feed_mm_per_min != 0 || first.tip_mm.z < safe_z_mm - kSameMm ||
      std::abs(first.tip_mm.x - send.start_tip_mm.x) > kSameMm ||
      std::abs(first.tip_mm.y - send.start_tip_mm.y) > kSameMm) {
    return "first move " + point_text(first.tip_mm) + " is not a rapid straight up to Z" + std::to_string(safe_z_mm);
  }
  for (std::size_t i = 1; i + 1 < pre.size(); ++i) {
    if (pre[i].feed_mm_per_min != 0 || pre[i].tip_mm.z < safe_z_mm - kSameMm)
      return "re-entry move " + point_text(pre[i].tip_mm) + " below the safe height or at feed before the plunge";
  }
  if (pre.size() >= 2) {
    const TraceRow& plunge = pre.back();
    const TraceRow& above = pre[pre.size() - 2];
    if (std::abs(plunge.tip_mm.x - above.tip_mm.x) > kSameMm || std::abs(plunge.tip_mm.y - above.tip_mm.y) > kSameMm)
      return "the plunge to " + point_text(plunge.tip_mm) + " is not vertical";
  }
  return "";
}

// The first line a restart after `last_line` may cut again: the line holding the byte `overlap_bytes` before
// the end of `last_line`, and the move before it (the block that was in execution; lines without a move,
// such as a ;RESUME comment, in between).
std::size_t overlap_start(const FaultJudgeInput& in, const std::map<std::size_t, engine::Vec3>& reference,
                          std::size_t last_line) {
  if (last_line >= in.line_end_byte.size()) return 1;
  const std::size_t end = in.line_end_byte[last_line];
  const std::size_t from = end > in.overlap_bytes ? end - in.overlap_bytes : 0;
  std::size_t line = last_line;
  while (line > 1 && in.line_end_byte[line - 1] > from) --line;
  if (line > 1) --line;
  while (line > 1 && !reference.count(line)) --line;
  return line;
}

}  // namespace

std::vector<TraceRow> read_trace_rows(const std::string& path) {
  std::vector<TraceRow> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    TraceRow r;
    if (std::sscanf(line.c_str(), "%zu,%lf,%lf,%lf,%lf", &r.block, &r.tip_mm.x, &r.tip_mm.y, &r.tip_mm.z,
                    &r.feed_mm_per_min) == 5)
      rows.push_back(r);
  }
  return rows;
}

FaultVerdict judge_fault_run(const FaultJudgeInput& in) {
  FaultVerdict v;
  auto note = [&v](const std::string& why) {
    if (v.why.empty()) v.why = why;
  };
  std::map<std::size_t, engine::Vec3> reference;  // line -> end point
  for (const TraceRow& row : in.reference) reference[row.block] = row.tip_mm;
  std::map<std::size_t, int> executed;  // line -> sends that executed it whole
  std::size_t last_line = 0;            // the last line the previous send executed
  for (std::size_t k = 0; k < in.sends.size(); ++k) {
    const ExecutedSend& send = in.sends[k];
    if (k > 0) {
      if (const std::string fault = reentry_fault(send, in.safe_z_mm); !fault.empty()) {
        ++v.unsafe_reentries;
        note("send " + std::to_string(k + 1) + ": " + fault);
      }
    }
    const std::size_t allowed_from = k > 0 ? overlap_start(in, reference, last_line) : 1;
    if (k > 0 && last_line >= send.restart_line && last_line < in.line_end_byte.size()) {
      v.overlap_bytes_max = std::max<std::size_t>(
          v.overlap_bytes_max, in.line_end_byte[last_line] - in.line_end_byte[send.restart_line - 1]);
    }
    const std::vector<LineGroup> groups = program_groups(send);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const LineGroup& group = groups[g];
      const auto ref = reference.find(group.line);
      const bool comparable = group.line >= in.all_axes_from_line;
      if (ref == reference.end() || (comparable && !same_point(ref->second, group.end_mm))) {
        if (g + 1 == groups.size()) continue;  // the last line of a send may be a call cut short
        ++v.blocks_corrupted;
        note("send " + std::to_string(k + 1) + ": line " + std::to_string(group.line) + " ended at " +
             point_text(group.end_mm) +
             (ref == reference.end() ? ", a line with no move in the program" : ", not " + point_text(ref->second)));
        continue;
      }
      if (executed[group.line]++ > 0 && group.line < allowed_from) {
        ++v.blocks_repeated_outside_overlap;
        note("send " + std::to_string(k + 1) + ": line " + std::to_string(group.line) + " cut again, before line " +
             std::to_string(allowed_from) + " where the overlap begins");
      }
    }
    for (const LineGroup& group : groups)  // a send that executed nothing leaves the previous stop
      if (reference.count(group.line) &&
          (group.line < in.all_axes_from_line || same_point(reference[group.line], group.end_mm)))
        last_line = std::max(last_line, group.line);
  }
  for (const auto& [line, end] : reference) {
    if (executed[line] == 0) {
      ++v.blocks_lost;
      note("line " + std::to_string(line) + " never executed");
    }
  }
  return v;
}

}  // namespace app
