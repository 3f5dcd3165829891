#include "engine/geometry/drop_triangle.h"

#include <algorithm>
#include <cmath>

#include "engine/geometry/xy_barycentric.h"

namespace engine {
namespace {

// Facets steeper than this (|n.z| below it) are left to their edges and vertices: the facet solution
// divides by n.z, and near-vertical facets are touched at their rim anyway.
constexpr double kMinFacetNormalZ = 1e-9;

// Relative slack when testing whether a contact lies inside a facet or on a segment; a contact that falls
// just outside is found again, exactly, by the neighbouring edge or vertex.
constexpr double kInsideSlack = 1e-12;

bool offer(double centre_z, CCPoint::Contact kind, Vec3 cc, std::int64_t face, double& best_centre_z,
           CCPoint& contact) {
  if (!(centre_z > best_centre_z)) return false;
  best_centre_z = centre_z;
  contact = CCPoint{cc, kind, face};
  return true;
}

bool vertex_drop(const DropTriangle& tri, double x, double y, double r, double& best, CCPoint& contact) {
  bool improved = false;
  for (const Vec3& v : tri.v) {
    if (!(v.z + r > best)) continue;  // cannot win even straight above the vertex
    const double dx = x - v.x, dy = y - v.y;
    const double d2 = dx * dx + dy * dy;
    if (d2 > r * r) continue;
    // v.z + sqrt(r^2 - d2) > best, decided without the root when best is above the vertex.
    const double rise = best - v.z;
    if (rise >= 0 && !(rise * rise < r * r - d2)) continue;
    improved |= offer(v.z + std::sqrt(r * r - d2), CCPoint::Contact::Vertex, v, tri.face, best, contact);
  }
  return improved;
}

// Ball against edge k (p -> q), solved in the vertical plane of the edge (see header).
bool edge_drop(const DropTriangle& tri, int k, double x, double y, double r, double& best, CCPoint& contact) {
  const DropTriangle::Edge& e = tri.edge[k];
  if (e.length_xy == 0) return false;  // vertical: its top vertex is the contact
  const Vec3 p = tri.v[k], q = tri.v[(k + 1) % 3];
  const double wx = x - p.x, wy = y - p.y;
  const double d = wx * e.uy - wy * e.ux;  // signed XY distance from the edge's line
  if (d * d >= r * r) return false;
  const double t_centre = wx * e.ux + wy * e.uy;  // along the edge from p, in XY mm
  // The centre rises s * secant above the line at t_centre; decide "cannot win" without the root.
  const double base_z = p.z + e.slope * t_centre;
  const double rise = best - base_z;
  if (rise >= 0 && !(rise * rise < (r * r - d * d) * (e.secant * e.secant))) return false;
  const double s = std::sqrt(r * r - d * d);  // radius of the ball's section in the edge's vertical plane
  const double t_contact = t_centre + s * e.slope / e.secant;
  if (t_contact < -kInsideSlack * e.length_xy || t_contact > e.length_xy * (1 + kInsideSlack)) return false;
  const double centre_z = base_z + s * e.secant;
  const double f = t_contact / e.length_xy;
  const Vec3 cc{p.x + (q.x - p.x) * f, p.y + (q.y - p.y) * f, p.z + (q.z - p.z) * f};
  return offer(centre_z, CCPoint::Contact::Edge, cc, tri.face, best, contact);
}

bool facet_drop(const DropTriangle& tri, double x, double y, double r, double& best, CCPoint& contact) {
  const Vec3 n = tri.normal_up;
  if (n.z < kMinFacetNormalZ) return false;
  const Vec3 a = tri.v[0];
  // Centre c = (x, y, zc) with n.(c - a) = r; contact = c - r n.
  const double centre_z = a.z + (r - n.x * (x - a.x) - n.y * (y - a.y)) / n.z;
  if (!(centre_z > best)) return false;
  const Vec3 cc{x - r * n.x, y - r * n.y, centre_z - r * n.z};
  // Inside test by barycentric coordinates in XY (the facet projects one-to-one since n.z > 0).
  const Vec3 b = tri.v[1], c = tri.v[2];
  const auto w = xy_barycentric(a, b, c, cc.x, cc.y);
  if (!w || w->l1 < -kInsideSlack || w->l2 < -kInsideSlack || w->l1 + w->l2 > 1 + kInsideSlack) return false;
  return offer(centre_z, CCPoint::Contact::Facet, cc, tri.face, best, contact);
}

}  // namespace

DropTriangle make_drop_triangle(Vec3 a, Vec3 b, Vec3 c, std::int64_t face) {
  DropTriangle tri{};
  tri.v[0] = a;
  tri.v[1] = b;
  tri.v[2] = c;
  Vec3 n = (b - a).cross(c - a);
  const double length = n.norm();
  n = length > 0 ? n * (1 / length) : Vec3{};
  if (n.z < 0) n = n * -1.0;
  tri.normal_up = n;
  tri.x_min = std::min({a.x, b.x, c.x});
  tri.x_max = std::max({a.x, b.x, c.x});
  tri.y_min = std::min({a.y, b.y, c.y});
  tri.y_max = std::max({a.y, b.y, c.y});
  tri.z_max = std::max({a.z, b.z, c.z});
  tri.has_plane = n.z >= kMinFacetNormalZ;
  if (tri.has_plane) {
    tri.inv_normal_z = 1 / n.z;
    tri.plane_gx = -n.x / n.z;
    tri.plane_gy = -n.y / n.z;
    tri.plane_z0 = a.z - tri.plane_gx * a.x - tri.plane_gy * a.y;
  } else {
    tri.inv_normal_z = tri.plane_gx = tri.plane_gy = tri.plane_z0 = 0;
  }
  tri.face = face;
  for (int k = 0; k < 3; ++k) {
    const Vec3 p = tri.v[k], q = tri.v[(k + 1) % 3];
    const double ex = q.x - p.x, ey = q.y - p.y, ez = q.z - p.z;
    const double length_xy = std::sqrt(ex * ex + ey * ey);
    DropTriangle::Edge& e = tri.edge[k];
    if (length_xy <= 1e-12 * (1 + std::abs(ez))) {
      e = {0, 0, 0, 0, 1};
      continue;
    }
    e.ux = ex / length_xy;
    e.uy = ey / length_xy;
    e.length_xy = length_xy;
    e.slope = ez / length_xy;
    e.secant = std::sqrt(1 + e.slope * e.slope);
  }
  return tri;
}

bool drop_on_triangle(const DropTriangle& tri, double x_mm, double y_mm, double radius_mm, double& best_centre_z,
                      CCPoint& contact) {
  const double r = radius_mm;
  if (x_mm < tri.x_min - r || x_mm > tri.x_max + r || y_mm < tri.y_min - r || y_mm > tri.y_max + r) return false;
  // Bound from the plane: every contact with the triangle is a contact with its plane, and the ball
  // resting on the plane is the highest of those. So if that is not above the best, nothing here is.
  if (tri.has_plane &&
      !(tri.plane_z0 + tri.plane_gx * x_mm + tri.plane_gy * y_mm + r * tri.inv_normal_z > best_centre_z))
    return false;
  // Bound from the XY box: a corner or edge at XY distance >= d lifts the centre at most sqrt(r^2 - d^2)
  // above the top corner.
  const double dx = std::max({tri.x_min - x_mm, x_mm - tri.x_max, 0.0});
  const double dy = std::max({tri.y_min - y_mm, y_mm - tri.y_max, 0.0});
  const double d2 = dx * dx + dy * dy;
  if (d2 > r * r || !(tri.z_max + std::sqrt(r * r - d2) > best_centre_z)) return false;
  // A facet contact is the highest contact with this triangle when it exists (the ball rests on the
  // plane); otherwise the highest of the edge and vertex contacts is.
  if (facet_drop(tri, x_mm, y_mm, r, best_centre_z, contact)) return true;
  bool improved = vertex_drop(tri, x_mm, y_mm, r, best_centre_z, contact);
  for (int k = 0; k < 3; ++k) improved |= edge_drop(tri, k, x_mm, y_mm, r, best_centre_z, contact);
  return improved;
}

}  // namespace engine
