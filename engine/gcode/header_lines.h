#pragma once
// The two punched-tape header lines, for parse_block(): "%_N_NAME_MPF" (or _SPF) and ";$PATH=/_N_MPF_DIR".
#include <string_view>

#include "engine/gcode/parser.h"

namespace engine {

/// `text` starts with '%': a Header block (program_name, program_suffix) or a BadHeader error.
ParseResult parse_header_line(std::string_view text, Block block, const DialectLimits& limits);

/// `text` starts with ";$PATH=": a Path block (path) or a BadHeader error.
ParseResult parse_path_line(std::string_view text, Block block);

}  // namespace engine
