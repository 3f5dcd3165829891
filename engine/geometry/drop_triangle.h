#pragma once
// One triangle prepared for the ball drop-cutter, and the closed-form contact of a ball with it.
//
//   facet:  centre on the plane offset by r along the up-facing unit normal n; contact = centre - r n,
//           valid when the contact lies inside the triangle.
//   edge:   in the vertical plane of the edge, the ball cuts a circle of radius s = sqrt(r^2 - d^2)
//           (d = XY distance of the line x,y to the edge's XY line); the circle rests on the edge's line:
//           centre z = z_line(t) + s sqrt(1 + m^2) (m = slope), valid when the contact lies on the segment.
//   vertex: centre z = v.z + sqrt(r^2 - |xy - v.xy|^2).
// Vertical facets and vertical edges are covered by their edges and vertices.
#include <cstdint>

#include "engine/geometry/cc_point.h"
#include "engine/core/vec3.h"

namespace engine {

struct DropTriangle {
  Vec3 v[3];                          // corners, mm
  Vec3 normal_up;                     // unit normal with z >= 0 (zero vector for a degenerate triangle)
  double x_min, x_max, y_min, y_max;  // XY bounding box of the corners
  double z_max;                       // top corner height: no contact lifts the centre above z_max + r
  // Plane z = plane_z0 + plane_gx x + plane_gy y and 1 / n.z, for the cheap bound "the ball resting on the
  // plane is the highest contact with the triangle": centre z <= plane(x, y) + r / n.z. Unused if vertical.
  double plane_z0, plane_gx, plane_gy, inv_normal_z;
  bool has_plane;
  std::int64_t face;  // face index in the design mesh
  // Edge k runs v[k] -> v[(k+1)%3]: XY unit direction, XY length, slope dz per XY mm, sqrt(1 + slope^2).
  // length_xy = 0 marks a vertical edge (left to its top vertex).
  struct Edge {
    double ux, uy, length_xy, slope, secant;
  } edge[3];
};

/// Prepares triangle (a, b, c) with face index `face`.
DropTriangle make_drop_triangle(Vec3 a, Vec3 b, Vec3 c, std::int64_t face);

/// Highest ball-centre height at (x, y) at which a ball of radius r touches `tri`, if above `best_centre_z`:
/// then updates best_centre_z and `contact` and returns true. Otherwise leaves both unchanged.
bool drop_on_triangle(const DropTriangle& tri, double x_mm, double y_mm, double radius_mm, double& best_centre_z,
                      CCPoint& contact);

}  // namespace engine
