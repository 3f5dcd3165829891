#pragma once
// Orienting a cleaned soup: faces that share an edge are made to traverse it in opposite directions
// (breadth-first over edges shared by exactly two faces), then each orientable patch is turned so its
// normals face +Z on average (sum of area * n.z >= 0) or, for a closed patch, outwards (positive volume).
#include <cstdint>

#include "engine/core/vec3.h"
#include "engine/mesh/triangle_soup.h"

namespace engine {

struct OrientationResult {
  std::int64_t faces_flipped = 0;         // triangles whose corner order was reversed
  std::int64_t non_manifold_edges = 0;    // edges used by more than two triangles
  std::int64_t non_orientable_edges = 0;  // manifold edges left inconsistent (Moebius-like patches)
  Vec3 first_non_manifold_mm;             // an endpoint of the first non-manifold edge
  Vec3 first_non_orientable_mm;
};

/// Reorders triangle corners of `soup` in place as described above.
OrientationResult orient_soup(TriangleSoup& soup);

}  // namespace engine
