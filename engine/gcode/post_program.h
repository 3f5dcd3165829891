#pragma once
// post_program: the whole post-processing step the planner and `spiraldnc post` share:
//   ToolPath --PathMerger(tolerance, arcs, guard)--> GcodeWriter --> program file (atomic).
#include <filesystem>
#include <string>

#include "engine/gcode/gcode_writer.h"
#include "engine/gcode/path_merger.h"
#include "engine/toolpath/tool_path.h"

namespace engine {

struct PostResult {
  PostReport report;
  MergeStats merge;
};

/// Posts `path` to `program_file` (written atomically).
/// Throws common::InputError for bad settings, common::RuntimeError when a file cannot be written.
PostResult post_program(const ToolPath& path, const PostSettings& settings, const MergeOptions& merge,
                        const std::filesystem::path& program_file);

/// The same into a string (no files; tests and benchmarks).
std::string post_to_string(const ToolPath& path, const PostSettings& settings, const MergeOptions& merge,
                           PostResult* result = nullptr);

}  // namespace engine
