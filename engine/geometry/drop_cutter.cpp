#include "engine/geometry/drop_cutter.h"

#include "common/parallel_for.h"
#include "engine/core/face_vertices.h"
#include "engine/geometry/xy_barycentric.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace engine {
namespace {

// Floats no greater (no smaller) than v: the packed boxes must contain the exact ones.
float float_down(double v) {
  const auto f = static_cast<float>(v);
  return static_cast<double>(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float float_up(double v) {
  const auto f = static_cast<float>(v);
  return static_cast<double>(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

constexpr double kTangentBoundMargin = 1e-9;  // mm: rounding of the bound against the solve

// The prepared triangles of the mesh's live faces, in face order, on every core (a face that is deleted or
// not a triangle takes no slot).
LargeBuffer<DropTriangle> prepare_triangles(const TriMesh& mesh) {
  const LargeBuffer<FaceVertices> faces = face_vertices(mesh);
  LargeBuffer<DropTriangle> triangles;
  common::parallel_compact(
      faces.size(), [&](std::size_t f) { return faces[f].live; }, [&](std::size_t count) { triangles.resize(count); },
      [&](std::size_t f, std::size_t slot) {
        const auto point = [&](int k) { return to_vec3(mesh.point(TriMesh::VertexHandle(faces[f].corner[k]))); };
        triangles[slot] = make_drop_triangle(point(0), point(1), point(2), static_cast<std::int64_t>(f));
      });
  return triangles;
}

void check_radius(double radius_mm) {
  if (!(radius_mm > 0) || !std::isfinite(radius_mm))
    throw common::InputError("drop-cutter radius must be a positive number of mm, got " + std::to_string(radius_mm));
}

DropResult finish(double best_centre_z, const CCPoint& contact, double radius_mm) {
  DropResult result;
  if (contact.contact == CCPoint::Contact::None) return result;
  result.hit = true;
  result.tip_z_mm = best_centre_z - radius_mm;
  result.contact = contact;
  return result;
}

}  // namespace

DropCutter::DropCutter(const TriMesh& design_mesh, double radius_mm)
    : radius_mm_((check_radius(radius_mm), radius_mm)),
      triangles_(prepare_triangles(design_mesh)),
      bins_(TriangleBins::of_boxes(boxes_of(triangles_), radius_mm)) {
  bounds_.resize(triangles_.size());
  const double r = radius_mm_;
  struct alignas(64) Longest {  // each worker's longest edge, a cache line apart (a maximum: any split)
    double edge_mm = 0;
  };
  std::vector<Longest> longest(common::worker_slots());
  common::parallel_for(
      triangles_.size(),
      [&](std::size_t i, unsigned worker) {
        const DropTriangle& t = triangles_[i];
        Bound b{std::numeric_limits<double>::infinity(),
                0,
                0,
                0,
                (t.v[0].x + t.v[1].x + t.v[2].x) / 3,
                (t.v[0].y + t.v[1].y + t.v[2].y) / 3,
                {t.v[0], t.v[1], t.v[2]}};
        if (t.has_plane) {
          b.plane_centre_z0 = t.plane_z0 + r * t.inv_normal_z;
          b.plane_gx = t.plane_gx;
          b.plane_gy = t.plane_gy;
          b.plane_z0 = t.plane_z0;
        }
        bounds_[i] = b;
        double& edge_mm = longest[worker].edge_mm;
        for (int k = 0; k < 3; ++k) edge_mm = std::max(edge_mm, distance(t.v[k], t.v[(k + 1) % 3]));
      },
      4096);
  for (const Longest& worker : longest) longest_edge_mm_ = std::max(longest_edge_mm_, worker.edge_mm);
  packed_.resize(bins_.all_items().size());
  common::parallel_for(
      bins_.bin_count(),
      [&](std::size_t bin, unsigned) {
        const std::span<const std::uint32_t> items = bins_.bin_items(bin);
        if (items.empty()) return;
        const BinCell here = bins_.cell_of(bin);
        PackedBox* packed = packed_.data() + bins_.offset_of(items);
        for (std::size_t k = 0; k < items.size(); ++k) {
          const DropTriangle& t = triangles_[items[k]];
          const BinRange cells = bins_.cells_of(box_of(t.v[0], t.v[1], t.v[2]));
          const auto home = static_cast<std::uint8_t>(
              (cells.x0 == here.column ? kHomeLeft : 0) | (cells.x1 == here.column ? kHomeRight : 0) |
              (cells.y0 == here.row ? kHomeBelow : 0) | (cells.y1 == here.row ? kHomeAbove : 0));
          packed[k] = {float_down(t.x_min), float_up(t.x_max), float_down(t.y_min),
                       float_up(t.y_max),   float_up(t.z_max), home};
        }
      },
      64);
  fit_bin_planes();
  release_cached_large_buffers();  // the temporary boxes' buffer is not kept for later stages
}

// The least-squares plane of a bin's corners, lifted to pass above all of them (flat where they are
// collinear: then a bound by the highest corner).
void DropCutter::fit_bin_planes() {
  planes_.assign(bins_.bin_count(), BinPlane{});
  common::parallel_for(
      bins_.bin_count(),
      [&](std::size_t bin, unsigned) {
        const std::span<const std::uint32_t> items = bins_.bin_items(bin);
        if (items.empty()) return;
        const Vec3 origin = triangles_[items.front()].v[0];
        double sxx = 0, sxy = 0, syy = 0, sx = 0, sy = 0, sz = 0, sxz = 0, syz = 0, n = 0;
        BinPlane plane{0,
                       0,
                       0,
                       std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()};
        for (const std::uint32_t t : items)
          for (const Vec3& v : triangles_[t].v) {
            const double x = v.x - origin.x, y = v.y - origin.y, z = v.z - origin.z;
            sxx += x * x, sxy += x * y, syy += y * y, sx += x, sy += y, sz += z, sxz += x * z, syz += y * z, n += 1;
            plane.x_min = std::min(plane.x_min, v.x), plane.x_max = std::max(plane.x_max, v.x);
            plane.y_min = std::min(plane.y_min, v.y), plane.y_max = std::max(plane.y_max, v.y);
          }
        // Centred normal equations of z = c + gx x + gy y.
        const double cxx = sxx - sx * sx / n, cxy = sxy - sx * sy / n, cyy = syy - sy * sy / n;
        const double cxz = sxz - sx * sz / n, cyz = syz - sy * sz / n;
        const double det = cxx * cyy - cxy * cxy;
        if (det > 1e-12 * (cxx * cyy + 1e-300)) {
          plane.gx = (cxz * cyy - cyz * cxy) / det;
          plane.gy = (cyz * cxx - cxz * cxy) / det;
        }
        double a = -std::numeric_limits<double>::infinity();
        for (const std::uint32_t t : items)
          for (const Vec3& v : triangles_[t].v) a = std::max(a, v.z - plane.gx * v.x - plane.gy * v.y);
        plane.a = a;
        planes_[bin] = plane;
      },
      16);
}

// Every point p of the bin's triangles lies below the plane U, so the ball touches it at a centre height of at
// most g(p) = U(p) + sqrt(r^2 - |p - q|^2), which is concave over the disc of reach round q: below its tangent
// plane at any point c of the disc, whose largest value over the corners' box is at one of the box's corners.
// c is the box's point nearest g's own maximum (q + r G / sqrt(1 + |G|^2), G the plane's slope), where the
// tangent plane is tightest. +inf when that point is at the edge of reach (the gradient is unbounded there).
// On a smooth dense mesh this passes over the bins more than a bin or so from the contact, whose tops the
// reach test lets through wherever the surface slopes.
double DropCutter::bin_bound(const BinPlane& plane, double x_mm, double y_mm) const {
  const double r = radius_mm_;
  const double lift = r / std::sqrt(1 + plane.gx * plane.gx + plane.gy * plane.gy);
  const double cx = std::clamp(x_mm + plane.gx * lift, plane.x_min, plane.x_max);
  const double cy = std::clamp(y_mm + plane.gy * lift, plane.y_min, plane.y_max);
  const double qx = cx - x_mm, qy = cy - y_mm;
  const double s2 = r * r - (qx * qx + qy * qy);
  if (!(s2 > 1e-6 * r * r)) return std::numeric_limits<double>::infinity();
  const double s = std::sqrt(s2);
  const double dgx = plane.gx - qx / s, dgy = plane.gy - qy / s;
  const double top = plane.a + plane.gx * cx + plane.gy * cy + s;
  return top + std::max(dgx * (plane.x_min - cx), dgx * (plane.x_max - cx)) +
         std::max(dgy * (plane.y_min - cy), dgy * (plane.y_max - cy)) + kTangentBoundMargin;
}

std::optional<double> DropCutter::surface_z_mm(double x_mm, double y_mm) const {
  constexpr double kInside = -1e-9;  // weights this far below 0 still count (a point on a shared edge)
  std::optional<double> best;
  const std::span<const std::uint32_t> below = bins_.candidates(x_mm, y_mm);
  if (below.empty()) return best;
  const PackedBox* packed = packed_.data() + bins_.offset_of(below);  // the boxes first, as drop_above does
  for (std::size_t k = 0; k < below.size(); ++k) {
    const PackedBox& b = packed[k];
    if (best && b.z_max <= *best) break;  // highest z_max first: no later facet can be higher here
    if (x_mm < b.x_min || x_mm > b.x_max || y_mm < b.y_min || y_mm > b.y_max) continue;
    const DropTriangle& t = triangles_[below[k]];
    const auto w = xy_barycentric(t.v[0], t.v[1], t.v[2], x_mm, y_mm);
    if (!w || w->l1 < kInside || w->l2 < kInside || 1 - w->l1 - w->l2 < kInside) continue;
    const double z = t.v[0].z * (1 - w->l1 - w->l2) + t.v[1].z * w->l1 + t.v[2].z * w->l2;
    if (!best || z > *best) best = z;
  }
  return best;
}

DropResult DropCutter::drop(double x_mm, double y_mm) const {
  return drop_above(x_mm, y_mm, -std::numeric_limits<double>::infinity());
}

DropResult DropCutter::drop_above(double x_mm, double y_mm, double floor_tip_z_mm) const {
  const double r = radius_mm_;
  double best_centre_z = floor_tip_z_mm + r;
  CCPoint contact;
  // Seed: the triangles straight below (x, y) usually hold or nearly hold the answer, and a high best
  // early lets the bounds below reject most other candidates without solving them.
  const std::span<const std::uint32_t> below = bins_.candidates(x_mm, y_mm);
  // Outside the grid the span is empty and has no position in the bins' array (offset_of needs a real one).
  const PackedBox* packed = below.empty() ? nullptr : packed_.data() + bins_.offset_of(below);
  for (std::size_t k = 0; k < below.size(); ++k) {
    const PackedBox& b = packed[k];
    if (b.z_max + r <= best_centre_z) break;
    if (x_mm < b.x_min || x_mm > b.x_max || y_mm < b.y_min || y_mm > b.y_max) continue;
    drop_on_triangle(triangles_[below[k]], x_mm, y_mm, r, best_centre_z, contact);
  }
  const Query query{x_mm, y_mm, bins_.cell_at(x_mm, y_mm)};
  bins_.for_each_bin_near(x_mm, y_mm, r,
                          [&](std::span<const std::uint32_t> items, double d2, double top_z, std::size_t bin) {
                            solve_bin(items, d2, top_z, bin, query, best_centre_z, contact);
                          });
  return finish(best_centre_z, contact, r);
}

// A point at XY distance d from (x, y) and height z can lift the ball's centre to at most z + sqrt(r^2 - d^2):
// the bound for a bin (its top, its distance) and for a triangle (its top, its box's distance). Compared
// squared, so the common rejection needs no square root.
void DropCutter::solve_bin(std::span<const std::uint32_t> items, double distance2, double top_z_mm, std::size_t bin,
                           const Query& query, double& best_centre_z, CCPoint& contact) const {
  const double x_mm = query.x_mm, y_mm = query.y_mm;
  const BinCell here = bins_.cell_of(bin);
  const double r2 = radius_mm_ * radius_mm_;
  const double bin_reach2 = r2 - distance2;
  if (bin_reach2 < 0) return;
  auto below = [&](double z, double reach2) {  // z + sqrt(reach2) <= best
    const double gap = best_centre_z - z;
    return gap >= 0 && gap * gap >= reach2;
  };
  if (below(top_z_mm, bin_reach2)) return;
  if (bin_bound(planes_[bin], query.x_mm, query.y_mm) <= best_centre_z) return;
  // A triangle spanning several bins (a needle crosses a dozen) is filed in each: it is solved only in its
  // home, the bin of its box's point nearest (x, y), which for_each_bin_near always visits. On a needle mesh
  // this took a drop from 431 solves to 126 (of 256 triangles within reach). A query in another column (row)
  // than this bin's is at home here only for triangles whose first or last column (row) this is.
  const std::uint8_t needed = (query.cell.column < here.column   ? kHomeLeft
                               : query.cell.column > here.column ? kHomeRight
                                                                 : 0) |
                              (query.cell.row < here.row   ? kHomeBelow
                               : query.cell.row > here.row ? kHomeAbove
                                                           : 0);
  const PackedBox* packed = packed_.data() + bins_.offset_of(items);
  for (std::size_t k = 0; k < items.size(); ++k) {
    const PackedBox& p = packed[k];
    if (below(p.z_max, bin_reach2)) break;  // sorted by falling top: no later triangle of this bin can either
    const double dx = x_mm < p.x_min ? p.x_min - x_mm : (x_mm > p.x_max ? x_mm - p.x_max : 0.0);
    const double dy = y_mm < p.y_min ? p.y_min - y_mm : (y_mm > p.y_max ? y_mm - p.y_max : 0.0);
    const double reach2 = r2 - (dx * dx + dy * dy);
    if (reach2 < 0 || below(p.z_max, reach2) || (p.home & needed) != needed) continue;
    const std::uint32_t index = items[k];
    const Bound& b = bounds_[index];
    if (b.plane_centre_z0 + b.plane_gx * x_mm + b.plane_gy * y_mm <= best_centre_z) continue;
    if (std::isfinite(b.plane_centre_z0)) {
      const double tangent = tangent_bound(b, x_mm, y_mm, r2);
      if (tangent <= best_centre_z) continue;
      if (std::isinf(tangent) && window_bound(b, p, x_mm, y_mm, reach2) <= best_centre_z) continue;
    }
    drop_on_triangle(triangles_[index], x_mm, y_mm, radius_mm_, best_centre_z, contact);
  }
}

// Where every corner is within reach, the centre height at which the ball touches the point p of the triangle,
// f(p) = z(p) + sqrt(r^2 - |p - q|^2), is concave in p (z is linear on the facet): it lies below its tangent
// plane at the centroid c, whose largest value on the triangle is at a corner:
//   max f <= max_k z_k + s - (c - q) . (v_k - c) / s,   s = sqrt(r^2 - |c - q|^2).
// Near a smooth contact this is within about r^-1 e^2 / 8 of the truth (e the edge length), where the box and
// plane bounds above can be loose by e times the slope: on dense convex meshes it spares most solves.
// +inf when a corner is out of reach (f is not defined there).
double DropCutter::tangent_bound(const Bound& tri, double x_mm, double y_mm, double r2) {
  for (const Vec3& v : tri.v) {
    const double dx = v.x - x_mm, dy = v.y - y_mm;
    if (dx * dx + dy * dy >= r2) return std::numeric_limits<double>::infinity();
  }
  const double cx = tri.centroid_x, cy = tri.centroid_y;
  const double qx = cx - x_mm, qy = cy - y_mm;
  const double s = std::sqrt(r2 - (qx * qx + qy * qy)), inv_s = 1 / s;
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : tri.v) best = std::max(best, v.z - (qx * (v.x - cx) + qy * (v.y - cy)) * inv_s);
  return best + s + kTangentBoundMargin;
}

// A facet with a corner out of reach (a needle, a large flat facet) touches the ball only at points within r of
// (x, y) in XY, so inside its box clipped to the square of side 2r round (x, y). Its plane's highest value over
// that clipped box (at one of its corners), lifted by the reach at the box's distance, bounds the contact. The
// top of the whole box can lie far along a 25 mm needle; this one lies within r.
double DropCutter::window_bound(const Bound& tri, const PackedBox& box, double x_mm, double y_mm, double reach2) const {
  const double r = radius_mm_;
  const double x0 = std::max<double>(box.x_min, x_mm - r), x1 = std::min<double>(box.x_max, x_mm + r);
  const double y0 = std::max<double>(box.y_min, y_mm - r), y1 = std::min<double>(box.y_max, y_mm + r);
  const double gx = tri.plane_gx, gy = tri.plane_gy;
  const double top = tri.plane_z0 + std::max(gx * x0, gx * x1) + std::max(gy * y0, gy * y1);
  return std::min<double>(top, box.z_max) + std::sqrt(reach2) + kTangentBoundMargin;
}

LargeBuffer<DropResult> drop_grid(const DropCutter& cutter, const std::vector<double>& xs_mm,
                                  const std::vector<double>& ys_mm) {
  LargeBuffer<DropResult> results(xs_mm.size() * ys_mm.size());
  // A row at a time (the pool balances steep rows against flat ones); each result slot is written once.
  common::parallel_for(
      ys_mm.size(),
      [&](std::size_t j, unsigned) {
        for (std::size_t i = 0; i < xs_mm.size(); ++i) results[j * xs_mm.size() + i] = cutter.drop(xs_mm[i], ys_mm[j]);
      },
      1);
  return results;
}

DropResult drop_brute_force(const TriMesh& design_mesh, double radius_mm, double x_mm, double y_mm) {
  check_radius(radius_mm);
  double best_centre_z = -std::numeric_limits<double>::infinity();
  CCPoint contact;
  for (const DropTriangle& tri : prepare_triangles(design_mesh))
    drop_on_triangle(tri, x_mm, y_mm, radius_mm, best_centre_z, contact);
  return finish(best_centre_z, contact, radius_mm);
}

}  // namespace engine
