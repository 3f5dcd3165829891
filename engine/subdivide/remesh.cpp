#include "engine/subdivide/remesh.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "common/error.h"
#include "common/parallel_for.h"
#include "engine/subdivide/edge_collapse.h"

namespace engine {
namespace {

using VertexHandle = TriMesh::VertexHandle;
using EdgeHandle = TriMesh::EdgeHandle;
using Point = OpenMesh::Vec3d;

constexpr double kNegligibleMove = 0.02;    // of the vertex's interval
constexpr double kClearlyOver = 1.05;       // of max_ratio: the midpoint estimate's margin for a sample's shift
constexpr double kSettledFraction = 0.005;  // of the vertices: splits + collapses of a settled pass

// Samples at many (x, y) at once, in parallel (a drop on a dense mesh costs microseconds).
std::vector<std::optional<SurfaceSample>> sample_all(const SurfaceSampler& sampler,
                                                     const std::vector<Point>& requests) {
  std::vector<std::optional<SurfaceSample>> out(requests.size());
  common::parallel_for(
      requests.size(), [&](std::size_t i, unsigned) { out[i] = sampler(requests[i][0], requests[i][1]); }, 64);
  return out;
}

Point face_normal(const Point& a, const Point& b, const Point& c) { return OpenMesh::cross(b - a, c - a); }

bool turned_too_far(const Point& before, const Point& after, double min_dot) {
  const double l0 = before.norm(), l1 = after.norm();
  if (!(l1 > 1e-12 * (1 + l0))) return true;
  return l0 > 0 && OpenMesh::dot(before, after) < min_dot * l0 * l1;
}

class Remesher {
 public:
  Remesher(TriMesh& mesh, TriangleList& list, const SurfaceSampler& sampler, const RemeshOptions& options)
      : mesh_(mesh),
        list_(list),
        sampler_(sampler),
        options_(options),
        min_normal_dot_(std::cos(options.max_normal_change_deg * M_PI / 180)) {}

  // STEP 1: every edge over split_ratio is split at a sample below its XY midpoint.
  std::size_t split_long_edges() {
    std::vector<EdgeHandle> edges;
    std::vector<Point> midpoints;
    for (const auto edge : mesh_.edges()) {
      const VertexHandle va = mesh_.from_vertex_handle(mesh_.halfedge_handle(edge, 0));
      const VertexHandle vb = mesh_.to_vertex_handle(mesh_.halfedge_handle(edge, 0));
      const auto a = index(va), b = index(vb);
      // Edges below the CL floor are never split (triangle_list.h: a contact jumping across a bridged corner).
      if (edge_over_interval(list_, a, b) <= options_.split_ratio || below_cl_floor(list_, a, b)) continue;
      edges.push_back(edge);
      const Point mid = (list_.cl_points[a] + list_.cl_points[b]) * 0.5;
      midpoints.push_back(mid);
    }
    if (list_.vertex_count() + edges.size() > options_.vertex_limit)
      throw common::InputError("remeshing needs more than vertex_limit = " + std::to_string(options_.vertex_limit) +
                               " offset vertices (machine profile [job] vertex_limit)");
    const auto samples = sample_all(sampler_, midpoints);
    std::size_t splits = 0;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (!samples[i]) continue;
      const SurfaceSample& s = *samples[i];
      list_.add_vertex(s.cl_point, s.contact, s.interval_mm, s.curvature_radius_mm, s.concave_unreachable);
      mesh_.split(edges[i], s.cl_point);
      ++splits;
    }
    return splits;
  }

  // STEP 2: edges under collapse_ratio are collapsed: interior ones onto a sample below their midpoint (an
  // endpoint collapse would double its neighbours' edges), boundary ones under EdgeCollapser's rules.
  std::size_t collapse_short_edges() {
    struct Candidate {
      EdgeHandle edge;
      VertexHandle from, to;
    };
    std::vector<Candidate> interior;
    std::vector<Point> midpoints;
    // The candidates are judged on every core (reads only) and listed in edge order.
    common::parallel_compute_ordered_apply<std::optional<Candidate>>(
        mesh_.n_edges(),
        [&](std::size_t e) -> std::optional<Candidate> {
          const EdgeHandle edge(static_cast<int>(e));
          if (mesh_.status(edge).deleted()) return std::nullopt;
          const auto h = mesh_.halfedge_handle(edge, 0);
          const VertexHandle a = mesh_.from_vertex_handle(h), b = mesh_.to_vertex_handle(h);
          if (mesh_.is_boundary(a) || mesh_.is_boundary(b)) return std::nullopt;
          if (edge_over_interval(list_, index(a), index(b)) >= options_.collapse_ratio) return std::nullopt;
          if (merged_ring_clearly_too_long(a, b, midpoint(a, b))) return std::nullopt;
          return Candidate{edge, a, b};
        },
        [&](std::size_t, const std::optional<Candidate>& c) {
          if (!c) return;
          interior.push_back(*c);
          midpoints.push_back(midpoint(c->from, c->to));
        });
    const auto samples = sample_all(sampler_, midpoints);
    std::vector<std::uint8_t> touched(list_.vertex_count(), 0);
    std::size_t collapses = 0;
    for (std::size_t i = 0; i < interior.size(); ++i) {
      const Candidate& c = interior[i];
      // An earlier collapse re-points the edges of the vertex it removes: apply only to the edge as sampled.
      if (!samples[i] || mesh_.status(c.edge).deleted() || touched[index(c.from)] || touched[index(c.to)]) continue;
      const auto h = mesh_.halfedge_handle(c.edge, 0);
      if (mesh_.from_vertex_handle(h) != c.from || mesh_.to_vertex_handle(h) != c.to) continue;
      if (!try_midpoint_collapse(h, *samples[i])) continue;
      ++collapses;
      touched[index(c.to)] = 1;
      for (const auto w : mesh_.vv_range(c.to)) touched[index(w)] = 1;
    }
    const CollapseRules rules{options_.collapse_ratio, options_.max_ratio, options_.max_normal_change_deg,
                              options_.boundary_tolerance_mm};
    EdgeCollapser boundary_collapser(mesh_, list_, rules);
    for (const auto edge : mesh_.edges()) {
      const auto h = mesh_.halfedge_handle(edge, 0);
      if (!mesh_.is_boundary(mesh_.from_vertex_handle(h)) && !mesh_.is_boundary(mesh_.to_vertex_handle(h))) continue;
      if (boundary_collapser.try_collapse(h) || boundary_collapser.try_collapse(mesh_.opposite_halfedge_handle(h)))
        ++collapses;
    }
    return collapses;
  }

  // STEP 3: interior edges flipped when that brings the four vertices' valences closer to 6 (4 on a boundary).
  std::size_t flip_towards_valence() {
    // Valences and their targets are kept in arrays (OpenMesh counts a valence by circulating the ring), and
    // the cheap valence test comes before OpenMesh's flip check.
    std::vector<int> valence(mesh_.n_vertices()), target(mesh_.n_vertices());
    for (const auto v : mesh_.vertices()) {
      valence[v.idx()] = static_cast<int>(mesh_.valence(v));
      target[v.idx()] = mesh_.is_boundary(v) ? 4 : 6;
    }
    std::size_t flips = 0;
    for (const auto edge : mesh_.edges()) {
      if (mesh_.status(edge).deleted() || mesh_.is_boundary(edge)) continue;
      const auto h0 = mesh_.halfedge_handle(edge, 0), h1 = mesh_.halfedge_handle(edge, 1);
      const VertexHandle a = mesh_.to_vertex_handle(h1), b = mesh_.to_vertex_handle(h0);
      const VertexHandle c = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h0));
      const VertexHandle d = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h1));
      auto deviation = [&](VertexHandle v, int change) {
        return std::abs(valence[v.idx()] + change - target[v.idx()]);
      };
      const int before = deviation(a, 0) + deviation(b, 0) + deviation(c, 0) + deviation(d, 0);
      const int after = deviation(a, -1) + deviation(b, -1) + deviation(c, 1) + deviation(d, 1);
      if (after >= before || !mesh_.is_flip_ok(edge)) continue;
      if (edge_measure(list_, index(c), index(d), list_.interval_mm[index(c)]) > options_.max_ratio) continue;
      const Point pa = mesh_.point(a), pb = mesh_.point(b), pc = mesh_.point(c), pd = mesh_.point(d);
      const Point old0 = face_normal(pa, pb, pc), old1 = face_normal(pb, pa, pd);
      const Point new0 = face_normal(pa, pd, pc), new1 = face_normal(pb, pc, pd);
      if (turned_too_far(old0, old1, min_normal_dot_)) continue;  // a ridge: flipping would cut it
      if (turned_too_far(old0, new0, min_normal_dot_) || turned_too_far(old1, new1, min_normal_dot_)) continue;
      mesh_.flip(edge);
      --valence[a.idx()], --valence[b.idx()], ++valence[c.idx()], ++valence[d.idx()];
      ++flips;
    }
    return flips;
  }

  // STEP 4: interior vertices relaxed towards their ring's centroid, each move re-sampled and checked.
  std::size_t relax_vertices() {
    std::vector<VertexHandle> movable;
    std::vector<Point> targets;
    // The targets are computed on every core (reads only) and listed in vertex order.
    common::parallel_compute_ordered_apply<std::optional<Point>>(
        mesh_.n_vertices(), [&](std::size_t i) { return relaxed_target(VertexHandle(static_cast<int>(i))); },
        [&](std::size_t i, const std::optional<Point>& target) {
          if (!target) return;
          movable.push_back(VertexHandle(static_cast<int>(i)));
          targets.push_back(*target);
        });
    const auto samples = sample_all(sampler_, targets);
    std::size_t moves = 0;
    for (std::size_t i = 0; i < movable.size(); ++i) {
      if (samples[i] && try_move(movable[i], *samples[i])) ++moves;
    }
    return moves;
  }

 private:
  static std::uint32_t index(VertexHandle v) { return static_cast<std::uint32_t>(v.idx()); }

  Point midpoint(VertexHandle a, VertexHandle b) const { return (mesh_.point(a) + mesh_.point(b)) * 0.5; }

  // Where relaxation would move an interior vertex: towards its ring's centroid, in its tangent plane; none for a
  // boundary vertex, a vertex with fewer than three neighbours or one already near its centroid.
  std::optional<Point> relaxed_target(VertexHandle v) const {
    if (mesh_.status(v).deleted() || mesh_.is_boundary(v) || mesh_.valence(v) < 3) return std::nullopt;
    Point centroid(0, 0, 0), normal(0, 0, 0);
    int ring = 0;
    for (const auto w : mesh_.vv_range(v)) {
      centroid += mesh_.point(w);
      ++ring;
    }
    for (const auto face : mesh_.vf_range(v)) normal += mesh_.calc_face_normal(face);
    if (ring == 0 || !(normal.norm() > 0)) return std::nullopt;
    normal.normalize();
    const Point p = mesh_.point(v);
    Point step = centroid / ring - p;
    step -= OpenMesh::dot(step, normal) * normal;
    // A vertex already near its centroid is left alone: the drop it would cost changes almost nothing.
    if (options_.relax_step * step.norm() < kNegligibleMove * list_.interval_mm[index(v)]) return std::nullopt;
    return p + options_.relax_step * step;
  }

  // Before sampling: the merged vertex lands near the edge's midpoint (CL and contact), so a ring edge from
  // there already well over max_ratio means the collapse would be refused. Most short edges of a settled mesh
  // are refused this way; skipping their samples and link checks is most of a pass.
  bool merged_ring_clearly_too_long(VertexHandle a, VertexHandle b, const Point& mid_cl) const {
    const std::uint32_t ia = index(a), ib = index(b);
    const Point mid_contact = (list_.contacts[ia] + list_.contacts[ib]) * 0.5;
    const double interval = std::min(list_.interval_mm[ia], list_.interval_mm[ib]);
    const double limit = kClearlyOver * options_.max_ratio;
    for (const VertexHandle end : {a, b}) {
      for (const auto w : mesh_.vv_range(end)) {
        if (w == a || w == b) continue;
        const std::uint32_t iw = index(w);
        const double reach = limit * std::min(interval, list_.interval_mm[iw]);
        const double was = std::max((list_.cl_points[index(end)] - list_.cl_points[iw]).norm(),
                                    (list_.contacts[index(end)] - list_.contacts[iw]).norm());
        const double allowed = allowed_after_collapse(was, reach);
        if ((mid_cl - list_.cl_points[iw]).sqrnorm() > allowed * allowed ||
            (mid_contact - list_.contacts[iw]).sqrnorm() > allowed * allowed)
          return true;
      }
    }
    return false;
  }

  double worst_ring_measure(VertexHandle v) const {
    double worst = 0;
    for (const auto w : mesh_.vv_range(v))
      worst = std::max(worst, edge_measure(list_, index(v), index(w), list_.interval_mm[index(v)]));
    return worst;
  }

  // Collapses v = from(h) into u = to(h) with u moved onto the sample, when every edge of the merged ring stays
  // within max_ratio, no surviving face turns too far and OpenMesh's link condition holds.
  bool try_midpoint_collapse(TriMesh::HalfedgeHandle h, const SurfaceSample& s) {
    const VertexHandle v = mesh_.from_vertex_handle(h), u = mesh_.to_vertex_handle(h);
    if (!mesh_.is_collapse_ok(h)) return false;
    const std::uint32_t iu = index(u);
    // A ring edge already over the bound (a needle's long side) may stay about as long (edge_collapse.h).
    std::vector<double> allowed_before;
    for (const VertexHandle end : {u, v}) {
      for (const auto w : mesh_.vv_range(end)) {
        if (w == u || w == v) continue;
        const double was = edge_measure(list_, index(end), index(w), list_.interval_mm[index(end)]);
        allowed_before.push_back(allowed_after_collapse(was, options_.max_ratio));
      }
    }
    const SurfaceSample old = sample_of(iu);
    assign(u, s);
    bool ok = true;
    std::size_t ring = 0;
    for (const VertexHandle end : {u, v}) {
      for (const auto w : mesh_.vv_range(end)) {
        if (w == u || w == v) continue;
        if (edge_measure(list_, iu, index(w), s.interval_mm) > allowed_before[ring++]) ok = false;
      }
      for (const auto face : mesh_.vf_range(end)) {
        if (!ok) break;
        Point corner[3], before[3];
        int k = 0;
        bool has_both = false;
        for (const auto c : mesh_.fv_range(face)) {
          if (k == 3) break;
          has_both = has_both || (end == u ? c == v : c == u);
          before[k] = c == u ? old.cl_point : mesh_.point(c);
          corner[k++] = c == v ? s.cl_point : mesh_.point(c);
        }
        if (has_both || k != 3) continue;  // removed by the collapse
        ok = !turned_too_far(face_normal(before[0], before[1], before[2]), face_normal(corner[0], corner[1], corner[2]),
                             min_normal_dot_);
      }
    }
    if (!ok) {
      assign(u, old);
      return false;
    }
    list_.concave_unreachable[iu] |= list_.concave_unreachable[index(v)];
    mesh_.collapse(h);
    return true;
  }

  SurfaceSample sample_of(std::uint32_t i) const {
    return {list_.cl_points[i], list_.contacts[i], list_.interval_mm[i], list_.curvature_radius_mm[i],
            list_.concave_unreachable[i] != 0};
  }

  void assign(VertexHandle v, const SurfaceSample& x) {
    const std::uint32_t i = index(v);
    list_.cl_points[i] = x.cl_point;
    list_.contacts[i] = x.contact;
    list_.interval_mm[i] = x.interval_mm;
    list_.curvature_radius_mm[i] = x.curvature_radius_mm;
    list_.concave_unreachable[i] = x.concave_unreachable ? 1 : 0;
    mesh_.set_point(v, x.cl_point);
  }

  // Moves v onto the sample; undone if a ring edge passes the allowance (and is worse than before) or a face
  // turns too far.
  bool try_move(VertexHandle v, const SurfaceSample& s) {
    const std::uint32_t i = index(v);
    std::vector<Point> normals_before;
    for (const auto face : mesh_.vf_range(v)) normals_before.push_back(mesh_.calc_face_normal(face));
    const double worst_before = worst_ring_measure(v);
    const SurfaceSample old = sample_of(i);
    assign(v, s);
    bool ok = worst_ring_measure(v) <= std::max(options_.max_ratio, worst_before);
    std::size_t k = 0;
    for (const auto face : mesh_.vf_range(v)) {
      if (!ok) break;
      ok = !turned_too_far(normals_before[k++], mesh_.calc_face_normal(face), min_normal_dot_);
    }
    if (!ok) assign(v, old);
    return ok;
  }

  TriMesh& mesh_;
  TriangleList& list_;
  const SurfaceSampler& sampler_;
  const RemeshOptions& options_;
  double min_normal_dot_;
};

}  // namespace

RemeshResult remesh_towards_interval(TriangleList& list, const SurfaceSampler& sampler, const RemeshOptions& options) {
  RemeshResult result;
  TriMesh mesh;
  if (build_tri_mesh(list, &mesh) > 0) return result;
  result.vertices_before = list.vertex_count();
  Remesher remesher(mesh, list, sampler, options);
  for (int pass = 0; pass < options.max_passes; ++pass) {
    const std::size_t splits = remesher.split_long_edges();
    const std::size_t collapses = remesher.collapse_short_edges();
    result.flips += remesher.flip_towards_valence();
    result.moves += remesher.relax_vertices();
    result.splits += splits;
    result.collapses += collapses;
    ++result.passes;
    // A dense start needs a pass per halving of its density; once the counts barely change, relaxing more
    // only costs drops.
    if (pass >= 2 &&
        static_cast<double>(splits + collapses) < kSettledFraction * static_cast<double>(list.vertex_count()))
      break;
  }
  result.splits += remesher.split_long_edges();  // relaxation may leave a few edges just over the interval
  rebuild_list(mesh, list);
  result.vertices_after = list.vertex_count();
  return result;
}

}  // namespace engine
