#include "engine/plan/minimal_802d_writer.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "common/error.h"

namespace engine {
namespace {

class BlockWriter {
 public:
  BlockWriter(const common::MachineProfile& m, std::string& out) : m_(m), out_(out), n_(m.block_number_start) {}
  void block(const std::string& words) {
    std::string line;
    if (m_.block_numbers) {
      line.push_back('N');
      line.append(std::to_string(n_));
      line.push_back(' ');
      n_ += m_.block_number_step;
    }
    line.append(words);
    if (line.size() > m_.block_length_max_chars)
      throw common::InputError("program block longer than " + std::to_string(m_.block_length_max_chars) +
                               " characters: " + line.substr(0, 40) + "...");
    out_ += line + "\n";
  }
  std::string number(double v) const {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", m_.decimals, v);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
  }

 private:
  const common::MachineProfile& m_;
  std::string& out_;
  long n_;
};

}  // namespace

std::string program_name_from_path(const std::string& file_stem, std::size_t max_chars) {
  std::string name;
  for (char c : file_stem) {
    const auto u = static_cast<unsigned char>(c);
    name += std::isalnum(u) && u < 128 ? static_cast<char>(std::toupper(u)) : '_';
  }
  if (name.empty()) name = "SPIRAL";
  if (name.size() > max_chars) name.resize(max_chars);
  return name;
}

std::string write_minimal_802d_program(const ToolPath& path, const common::MachineProfile& machine,
                                       const common::ToolProfile& tool, const ProgramSettings& settings) {
  const std::string& name = settings.program_name;
  if (name.empty() || name.size() > machine.program_name_max_chars)
    throw common::InputError("program name '" + name + "' must have 1 to " +
                             std::to_string(machine.program_name_max_chars) + " characters");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw common::InputError("program name '" + name + "' may only use [0-9A-Za-z_]");
  std::string out = "%_N_" + name + "_MPF\n;$PATH=/_N_MPF_DIR\n";
  if (!settings.comment.empty()) out += ";" + settings.comment + "\n";
  BlockWriter w(machine, out);
  w.block(machine.safe_start_block);
  if (!machine.cancel_offsets_block.empty()) w.block(machine.cancel_offsets_block);
  w.block("T" + std::to_string(tool.tool_number) + " D" + std::to_string(tool.offset_number));
  w.block("S" + w.number(settings.spindle_rpm) + " M3");
  std::string last_x, last_y, last_z, last_f;
  int motion = 0;  // 0 = G0, 1 = G1: the approach block below sets G0
  std::size_t resume_index = 0;
  const Vec3 start = path.start_tip_mm();
  w.block("G0 Z" + w.number(start.z));
  last_z = w.number(start.z);
  for (const Move& m : path.moves()) {
    if (m.kind != MoveKind::Rapid && m.kind != MoveKind::Feed)
      throw common::InputError("the minimal 802D writer writes straight moves only (G0/G1)");
    if (m.resume_point) out += ";RESUME " + std::to_string(resume_index++) + "\n";
    const int g = m.kind == MoveKind::Rapid ? 0 : 1;
    const std::string x = w.number(m.end_tip_mm.x), y = w.number(m.end_tip_mm.y), z = w.number(m.end_tip_mm.z);
    if (x == last_x && y == last_y && z == last_z) continue;  // no motion at the program's resolution
    std::string words;
    auto word = [&words](char letter, const std::string& value) {
      words.push_back(letter);
      words.append(value);
      words.push_back(' ');
    };
    if (g != motion) words.append(g == 0 ? "G0 " : "G1 "), motion = g;
    if (x != last_x) word('X', x), last_x = x;
    if (y != last_y) word('Y', y), last_y = y;
    if (z != last_z) word('Z', z), last_z = z;
    if (g == 1) {
      const std::string f = w.number(m.feed_mm_per_min);
      if (f != last_f) word('F', f), last_f = f;
    }
    words.pop_back();
    w.block(words);
  }
  w.block("M5");
  w.block("M30");
  return out;
}

}  // namespace engine
