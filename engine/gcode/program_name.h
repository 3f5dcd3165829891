#pragma once
// 802D program names: %_N_<NAME>_MPF with NAME of [0-9A-Za-z_], the first two characters letters, at most
// 16 characters (802D Programming and Operating, program names; the profile's limit).
#include <cstddef>
#include <string>
#include <string_view>

namespace engine {

/// Empty when `name` is a valid program name within `max_chars`; else the reason, e.g.
/// "program name 'A-B' has '-' at position 2: only letters, digits and '_' are allowed".
std::string program_name_problem(std::string_view name, std::size_t max_chars = 16);

/// A valid name derived from a file stem: upper case, other characters -> '_', "PR" before a stem whose first
/// two characters are not both letters, cut to `max_chars` ("part-1" -> "PART_1", "3d" -> "PR3D"). Never empty.
std::string program_name_from_stem(std::string_view stem, std::size_t max_chars = 16);

/// The header line "%_N_<NAME>_MPF" and the path line ";$PATH=/_N_MPF_DIR".
std::string program_header_line(std::string_view name);
inline constexpr const char* kMpfPathLine = ";$PATH=/_N_MPF_DIR";

}  // namespace engine
