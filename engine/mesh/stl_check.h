#pragma once
// Checks an STL file before OpenMesh reads it: OpenMesh takes a binary STL whose size disagrees with its
// triangle count for ASCII and reads garbage, and feeds NaN corners into its vertex map.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace engine {

struct StlCheck {
  bool binary = false;
  std::int64_t triangles = 0;  // from the header (binary) or the count of "endfacet" (ASCII)
};

/// Classifies `path` as ASCII or binary STL and checks it. Throws InputError naming the file for a binary
/// STL shorter than 84 bytes or whose size is not 84 + 50 * (header triangle count), and for a non-finite
/// corner coordinate in a binary STL (naming the triangle).
StlCheck check_stl_file(const std::filesystem::path& path);

/// The same checks on the file's bytes already in memory; `name` names the file in messages.
StlCheck check_stl_bytes(std::string_view bytes, const std::string& name);

/// The triangle count the header of a binary STL claims, read from the file's first bytes only (no full read),
/// or -1 when `path` looks like ASCII STL or its size disagrees with the count (check_stl_file names that).
std::int64_t binary_stl_header_triangles(const std::filesystem::path& path);

}  // namespace engine
