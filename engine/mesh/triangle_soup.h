#pragma once
// TriangleSoup: triangles as corner indices into a point list, before any topology is built. The loader
// welds, cleans and orients a soup, then assembles the TriMesh from it.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/core/vec3.h"
#include "engine/core/large_array.h"

namespace engine {

struct TriangleSoup {
  LargeArray<Vec3> points_mm;
  LargeArray<std::array<std::int64_t, 3>> triangles;  // indices into points_mm
};

}  // namespace engine
