#pragma once
// ClSurfaceInterpolator: a cheap stand-in for the drop-cutter while remeshing. It keeps a snapshot of the exact
// CL mesh (every vertex a drop-cutter position) and answers "the CL surface at (x, y)" by linear interpolation
// in the triangle below (x, y): CL point and contact interpolated, the interval the smallest of the three. A
// drop on a dense design mesh costs tens of microseconds; this costs well under one, and the remesher asks
// hundreds of thousands of times. The interpolated points lie on chords of the CL surface (below it where it is
// convex), so the caller re-drops every vertex once the remeshing is done.
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/geometry/triangle_bins.h"
#include "engine/subdivide/remesh.h"
#include "engine/subdivide/triangle_list.h"

namespace engine {

class ClSurfaceInterpolator {
 public:
  /// Snapshots `list` (its triangles should not overlap in XY: an exact CL mesh is a height field).
  explicit ClSurfaceInterpolator(const TriangleList& list);

  /// The interpolated sample at (x, y), or nothing outside every triangle. const and thread-safe.
  std::optional<SurfaceSample> sample(double x_mm, double y_mm) const;

 private:
  TriangleList list_;
  LargeArray<TriangleBox> boxes_;  // XY boxes of the CL triangles, in list order, for the bins
  TriangleBins bins_;
};

}  // namespace engine
