#pragma once
// A direct reader for binary STL (80-byte header, uint32 little-endian triangle count, then 50 bytes per
// triangle: normal, three corners as float32 x y z, uint16 attribute). Binary STL is read here rather than
// through OpenMesh::IO because OpenMesh's reader merges equal corners through a std::map (a node allocation
// and a log n search per corner: 1.6 s of a 1M-triangle file); this reader merges them by hashing the float
// bit patterns, with the same result. ASCII STL, OBJ, PLY and OFF still go through OpenMesh.
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/mesh/triangle_soup.h"

namespace engine {

/// Reads the triangles of the binary STL held in `bytes` (file `name`, for messages) (validated by check_stl_bytes:
/// size and finite corners) into `soup`: corners with identical coordinates (+0 and -0 alike) share one point, points
/// numbered in order of first appearance. A triangle with two identical corners keeps its points but is skipped, as
/// OpenMesh's reader does; the return value counts those.
std::int64_t read_binary_stl(std::string_view bytes, const std::string& name, TriangleSoup& soup);

}  // namespace engine
