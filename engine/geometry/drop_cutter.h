#pragma once
// DropCutter: the exact ball-end drop-cutter over a design mesh.
//
//        |  x, y fixed          drop(x, y) lowers a ball of radius r along the vertical line through (x, y)
//       .-.                     and returns the lowest TIP height at which the ball touches the mesh without
//      ( + )  <- centre         penetrating it: max over triangles of the highest centre height at which the
//       `-'   <- tip            ball touches that triangle's facet, one of its edges or a vertex, minus r.
//    ___/\_____ mesh            Contacts are solved in closed form (no sampling): exact to rounding, << 1e-4 mm.
//
// Triangles are binned over XY (TriangleBins). A drop first solves the triangles straight below (x, y), which
// usually hold the answer, then visits the bins within r: a bin, or the rest of a bin (sorted by falling top
// height), is skipped once its top lifted by the ball's reach at that distance, sqrt(r^2 - d^2), cannot rise
// above the best contact, and a whole bin once a ball resting on a plane above all its triangles cannot.
// Of a 1M-triangle mesh under a 4 mm ball only a few dozen triangles are solved.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "engine/geometry/cc_point.h"
#include "engine/geometry/drop_triangle.h"
#include "engine/geometry/triangle_bins.h"
#include "engine/core/large_array.h"
#include "engine/core/tri_mesh.h"

namespace engine {

struct DropResult {
  bool hit = false;     // false: no triangle within r of the vertical line (tip_z_mm is meaningless then)
  double tip_z_mm = 0;  // tool tip height (ball centre - r)
  CCPoint contact;      // where the ball touches
};

class DropCutter {
 public:
  /// Indexes the (non-deleted) faces of `design_mesh` for a ball of `radius_mm` (> 0, else InputError).
  /// The mesh is copied into the index: the DropCutter does not keep a reference to it.
  DropCutter(const TriMesh& design_mesh, double radius_mm);

  /// Lowest tip height at (x, y) where the ball touches but does not penetrate. const and thread-safe.
  DropResult drop(double x_mm, double y_mm) const;

  /// Like drop(), but also reports contact only if it lifts the tip above `floor_tip_z_mm`; cheaper when a
  /// caller already knows a lower bound (the search stops earlier). hit=false when nothing is above it.
  DropResult drop_above(double x_mm, double y_mm, double floor_tip_z_mm) const;

  /// Height of the mesh itself at (x, y): of the highest facet whose XY projection holds the point; nothing
  /// off the mesh. const and thread-safe.
  std::optional<double> surface_z_mm(double x_mm, double y_mm) const;

  double radius_mm() const { return radius_mm_; }
  Vec3 bounds_min_mm() const { return bins_.bounds_min_mm(); }  // of the mesh (not expanded by r)
  Vec3 bounds_max_mm() const { return bins_.bounds_max_mm(); }
  std::size_t triangle_count() const { return triangles_.size(); }
  double longest_edge_mm() const { return longest_edge_mm_; }  // of all the mesh's facets

 private:
  // The first rejection, in bin order beside the bins' entries (no indirection, 20 bytes a read): the XY box
  // and top as floats rounded outwards, so they only ever bound more loosely.
  // Its home flags say, without reading the triangle, whether this bin is its home for a query in another
  // column or row (TriangleBins::cells_of): the bin is the first (kHomeLeft) or last (kHomeRight) column it is
  // filed in, the first (kHomeBelow) or last (kHomeAbove) row.
  struct PackedBox {
    float x_min, x_max, y_min, y_max, z_max;
    std::uint8_t home;
  };
  static constexpr std::uint8_t kHomeLeft = 1, kHomeRight = 2, kHomeBelow = 4, kHomeAbove = 8;
  // The next rejections of one triangle, read before the triangle itself (120 bytes against its 304: near
  // a smooth contact on a dense mesh most reads stop here, and each is a miss in a large mesh's array).
  struct Bound {
    double plane_centre_z0, plane_gx, plane_gy;  // centre z on the plane <= z0 + gx x + gy y (+inf if vertical)
    double plane_z0;                             // the facet's own plane: z = plane_z0 + gx x + gy y
    double centroid_x, centroid_y;               // for the tangent-plane bound
    Vec3 v[3];                                   // the corners
  };
  // A plane above every corner of a bin's triangles, z <= a + gx x + gy y, and the XY box of those corners:
  // a bound of the whole bin's contact (bin_bound) that prunes the bins beside the contact on a smooth part,
  // where the bin's top lifted by the ball's reach does not.
  struct BinPlane {
    double a = 0, gx = 0, gy = 0;
    double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  };
  // The query of one drop: where, and the bin it falls in (for the triangles' home bins).
  struct Query {
    double x_mm, y_mm;
    BinCell cell;
  };
  void solve_bin(std::span<const std::uint32_t> items, double distance2, double top_z_mm, std::size_t bin,
                 const Query& query, double& best_centre_z, CCPoint& contact) const;
  /// Upper bound of the centre height touching `tri` from its tangent plane at the centroid (see the .cpp).
  static double tangent_bound(const Bound& tri, double x_mm, double y_mm, double r2);
  /// Upper bound of the centre height touching any triangle of a bin (see the .cpp).
  double bin_bound(const BinPlane& plane, double x_mm, double y_mm) const;
  void fit_bin_planes();
  /// Upper bound of the centre height touching a facet too long for the tangent bound (see the .cpp).
  double window_bound(const Bound& tri, const PackedBox& box, double x_mm, double y_mm, double reach2) const;
  double radius_mm_;
  double longest_edge_mm_ = 0;
  LargeBuffer<DropTriangle> triangles_;
  LargeBuffer<Bound> bounds_;
  TriangleBins bins_;
  LargeBuffer<PackedBox> packed_;  // parallel to bins_.all_items()
  std::vector<BinPlane> planes_;   // per bin
};

/// Drops at every grid point (xs[i], ys[j]), rows in parallel; result[j * xs.size() + i]. The batch form the benchmark,
/// Z-map rasters and baselines share.
LargeBuffer<DropResult> drop_grid(const DropCutter& cutter, const std::vector<double>& xs_mm,
                                  const std::vector<double>& ys_mm);

/// Reference: the same drop against every triangle, no index (for tests and audits). O(faces).
DropResult drop_brute_force(const TriMesh& design_mesh, double radius_mm, double x_mm, double y_mm);

}  // namespace engine
