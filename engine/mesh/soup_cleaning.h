#pragma once
// Cleaning a triangle soup: welding coincident vertices and dropping triangles that cannot be cut.
//
//   weld: points closer than `tolerance_mm` join the first point of their neighbourhood (a hash grid of
//         cells tolerance_mm wide; the 27 cells around a point are searched), deterministic in input order.
//   degenerate: a triangle with a repeated corner, or whose height over its longest edge is at most the
//         weld tolerance (a zero-area sliver), or a repeat of an earlier triangle (same three corners).
#include <cstdint>

#include "engine/core/vec3.h"
#include "engine/mesh/triangle_soup.h"

namespace engine {

struct CleaningResult {
  std::int64_t welded_vertices = 0;     // points merged into an earlier one (unused points not counted)
  std::int64_t degenerate_dropped = 0;  // repeated-corner and zero-area triangles
  std::int64_t duplicates_dropped = 0;  // triangles repeating an earlier one's corners
  Vec3 first_degenerate_mm;             // a corner of the first dropped triangle (for the warning)
  Vec3 first_duplicate_mm;
};

/// Welds, drops degenerate and repeated triangles, removes unused points; `soup` is rewritten in place.
CleaningResult clean_soup(TriangleSoup& soup, double tolerance_mm);

/// Axis-aligned bounds of the points (both zero for an empty soup).
void soup_bounds(const TriangleSoup& soup, Vec3& min_mm, Vec3& max_mm);

}  // namespace engine
