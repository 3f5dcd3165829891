#pragma once
// The resume sidecar: "<program>.resume.json" next to a program the post-processor wrote, listing each
// resume point's index, block number, line, byte offset and modal state, so `resume` can restart without
// rescanning. The program itself stays the authority: the sidecar names the program's byte size and the
// streamer must rescan (scan_to_block) when it does not match.
//
//   {"format":"spiraldnc-resume/1","program":"PART.MPF","program_bytes":12345,
//    "resume_points":[{"index":0,"block_number":60,"line":9,"byte_offset":180,
//                      "state":{"motion":"G1","plane":"G17",...,"position_tip_mm":[0,0,10]}}]}
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/gcode/gcode_writer.h"
#include "engine/gcode/modal_state.h"

namespace engine {

struct ResumeSidecar {
  std::string program;  // file name of the program (no folder)
  std::size_t program_bytes = 0;
  std::vector<WrittenResumePoint> resume_points;
};

/// The sidecar path of a program: "<program>.resume.json".
std::filesystem::path resume_sidecar_path(const std::filesystem::path& program);

/// JSON text of a sidecar (one object, keys as above).
std::string resume_sidecar_json(const ResumeSidecar& sidecar);

/// Parses sidecar JSON; throws common::InputError naming `source` and the bad key.
ResumeSidecar parse_resume_sidecar(const std::string& json_text, const std::string& source);

/// Writes it atomically (common::write_file_atomically) / reads it (InputError when missing or bad).
void write_resume_sidecar(const std::filesystem::path& path, const ResumeSidecar& sidecar);
ResumeSidecar read_resume_sidecar(const std::filesystem::path& path);

/// ModalState <-> JSON text of one object (used by the sidecar and the dnc journal).
std::string modal_state_json(const ModalState& state);
ModalState parse_modal_state_json(const std::string& json_text, const std::string& source);

}  // namespace engine
