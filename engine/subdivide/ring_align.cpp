#include "engine/subdivide/ring_align.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include "engine/subdivide/boundary_distance.h"
#include "engine/subdivide/edge_collapse.h"

namespace engine {
namespace {

using VertexHandle = TriMesh::VertexHandle;
constexpr int kOffLevel = -1;             // between two levels
constexpr int kNoField = -2;              // in an area without boundary: never touched
constexpr double kLevelTolerance = 1e-9;  // of the spacing: a value this close to a level is on it

struct Levels {
  std::vector<double> value;  // T, snapped onto a level where within the snap distance
  std::vector<int> level;     // level index, kOffLevel or kNoField
};

// STEP 1: the field, and which vertices lie on a level.
Levels classify(const TriMesh& mesh, const TriangleList& list, const RingAlignOptions& o) {
  Levels out;
  out.value = boundary_distance_in_intervals(mesh, list);
  out.level.assign(list.vertex_count(), kOffLevel);
  for (std::size_t v = 0; v < list.vertex_count(); ++v) {
    double& t = out.value[v];
    if (!std::isfinite(t)) {
      out.level[v] = kNoField;
      continue;
    }
    const double k = std::round(t / o.ring_spacing);
    if (std::abs(t - k * o.ring_spacing) <= o.snap_fraction * o.ring_spacing) {
      t = k * o.ring_spacing;
      out.level[v] = static_cast<int>(k);
    }
  }
  return out;
}

// STEP 2: slices every triangle along the levels into `out` (which starts as a copy of the vertices).
class Slicer {
 public:
  Slicer(const TriangleList& list, Levels& levels, double spacing, TriangleList& out)
      : list_(list), levels_(levels), spacing_(spacing), out_(out) {}

  void slice(const std::array<std::uint32_t, 3>& tri) {
    for (const std::uint32_t v : tri) {
      if (levels_.level[v] == kNoField) {
        out_.triangles.push_back(tri);
        return;
      }
    }
    // The perimeter, counter-clockwise, with every crossing of a level on its edges.
    perimeter_.clear();
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = tri[i], b = tri[(i + 1) % 3];
      perimeter_.push_back(a);
      append_crossings(a, b);
    }
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const std::uint32_t p : perimeter_) low = std::min(low, t(p)), high = std::max(high, t(p));
    if (perimeter_.size() == 3) {  // within one band, or flat on a level: kept whole
      out_.triangles.push_back(tri);
      return;
    }
    // One convex polygon per band [k s, (k + 1) s]: the perimeter points inside it, in order; fanned.
    const auto first = static_cast<long>(std::floor(low / spacing_ + kLevelTolerance));
    for (long k = first; static_cast<double>(k) * spacing_ < high - kLevelTolerance * spacing_; ++k) {
      const double lo = static_cast<double>(k) * spacing_, hi = lo + spacing_;
      polygon_.clear();
      for (const std::uint32_t p : perimeter_)
        if (t(p) >= lo - kLevelTolerance * spacing_ && t(p) <= hi + kLevelTolerance * spacing_) polygon_.push_back(p);
      for (std::size_t i = 1; i + 1 < polygon_.size(); ++i)
        out_.triangles.push_back({polygon_[0], polygon_[i], polygon_[i + 1]});
    }
  }

  std::size_t crossings() const { return crossings_; }

 private:
  double t(std::uint32_t v) const { return levels_.value[v]; }

  // The crossings of edge a -> b in order from a; made once per edge and shared by its two triangles.
  void append_crossings(std::uint32_t a, std::uint32_t b) {
    const double ta = t(a), tb = t(b);
    const double lo = std::min(ta, tb), hi = std::max(ta, tb);
    const auto k_first = static_cast<long>(std::floor(lo / spacing_ + kLevelTolerance)) + 1;
    const auto k_last = static_cast<long>(std::ceil(hi / spacing_ - kLevelTolerance)) - 1;
    if (k_last < k_first) return;
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    auto [it, fresh] = first_crossing_.try_emplace(key, static_cast<std::uint32_t>(out_.vertex_count()));
    if (fresh) make_crossings(std::min(a, b), std::max(a, b), k_first, k_last);
    const long count = k_last - k_first + 1;
    for (long i = 0; i < count; ++i) {
      const long rank = a < b ? i : count - 1 - i;  // stored in order from the lower-numbered end
      perimeter_.push_back(it->second + static_cast<std::uint32_t>(rank));
    }
  }

  void make_crossings(std::uint32_t u, std::uint32_t w, long k_first, long k_last) {
    const double tu = t(u), tw = t(w);
    const bool rising = tu < tw;
    const long count = k_last - k_first + 1;
    for (long i = 0; i < count; ++i) {
      const long k = rising ? k_first + i : k_last - i;  // in order going from u to w
      const double level_t = static_cast<double>(k) * spacing_;
      const double f = (level_t - tu) / (tw - tu);
      const std::uint32_t low_l = list_.interval_mm[u] <= list_.interval_mm[w] ? u : w;
      out_.add_vertex(list_.cl_points[u] * (1 - f) + list_.cl_points[w] * f,
                      list_.contacts[u] * (1 - f) + list_.contacts[w] * f, list_.interval_mm[low_l],
                      list_.curvature_radius_mm[low_l],
                      list_.concave_unreachable[u] != 0 || list_.concave_unreachable[w] != 0);
      levels_.value.push_back(level_t);
      levels_.level.push_back(static_cast<int>(k));
      ++crossings_;
    }
  }

  const TriangleList& list_;
  Levels& levels_;
  double spacing_;
  TriangleList& out_;
  std::unordered_map<std::uint64_t, std::uint32_t> first_crossing_;
  std::vector<std::uint32_t> perimeter_, polygon_;
  std::size_t crossings_ = 0;
};

// STEP 3: every off-level vertex removed and its star re-triangulated (ring_triangulation below), when some
// triangulation keeps every new edge within max_ratio and every new face turned less than the allowed angle.
class OffLevelRemover {
 public:
  OffLevelRemover(TriMesh& mesh, const TriangleList& list, const RingAlignOptions& o)
      : mesh_(mesh), list_(list), o_(o), min_dot_(std::cos(o.max_normal_change_deg * M_PI / 180)) {}

  bool remove(VertexHandle v) {
    if (mesh_.is_boundary(v) || !collect_ring(v)) return false;
    if (!triangulate()) return false;
    mesh_.delete_vertex(v, false);
    for (const auto& t : chosen_) {
      if (!mesh_.add_face(ring_[t[0]], ring_[t[1]], ring_[t[2]]).is_valid()) ++failed_adds_;
    }
    return true;
  }

  std::size_t failed_adds() const { return failed_adds_; }

 private:
  double measure(std::size_t i, std::size_t j) const {
    const auto a = static_cast<std::uint32_t>(ring_[i].idx()), b = static_cast<std::uint32_t>(ring_[j].idx());
    return edge_measure(list_, a, b, list_.interval_mm[a]);
  }

  // The one-ring of v counter-clockwise, and v's normal (sum of its face normals).
  bool collect_ring(VertexHandle v) {
    ring_.clear();
    normal_ = OpenMesh::Vec3d(0, 0, 0);
    const auto first = mesh_.halfedge_handle(v);
    auto h = first;
    do {
      if (mesh_.is_boundary(h) || ring_.size() > 16) return false;
      ring_.push_back(mesh_.to_vertex_handle(h));
      normal_ += mesh_.calc_face_normal(mesh_.face_handle(h));
      h = mesh_.opposite_halfedge_handle(mesh_.next_halfedge_handle(mesh_.next_halfedge_handle(h)));
    } while (h != first);
    return ring_.size() >= 3 && normal_.norm() > 0;
  }

  bool diagonal_ok(std::size_t i, std::size_t j) const {
    if (j == i + 1 || (i == 0 && j + 1 == ring_.size())) return true;  // a side of the star
    return measure(i, j) <= o_.max_ratio && !mesh_.find_halfedge(ring_[i], ring_[j]).is_valid();
  }

  bool face_ok(std::size_t i, std::size_t k, std::size_t j) const {
    const auto a = mesh_.point(ring_[i]), b = mesh_.point(ring_[k]), c = mesh_.point(ring_[j]);
    const auto n = OpenMesh::cross(b - a, c - a);
    const double l = n.norm();
    return l > 0 && OpenMesh::dot(n, normal_) >= min_dot_ * l * normal_.norm();
  }

  // Minimum over triangulations of the star polygon of the largest new-edge measure (dynamic programming over
  // its sub-polygons i..j); false when none is admissible.
  bool triangulate() {
    const std::size_t n = ring_.size();
    constexpr double kNone = std::numeric_limits<double>::infinity();
    cost_.assign(n * n, kNone);
    split_.assign(n * n, 0);
    for (std::size_t i = 0; i + 1 < n; ++i) cost_[i * n + i + 1] = 0;
    for (std::size_t span = 2; span < n; ++span) {
      for (std::size_t i = 0; i + span < n; ++i) {
        const std::size_t j = i + span;
        if (!diagonal_ok(i, j)) continue;
        const double own = (span == n - 1) ? 0 : measure(i, j);
        for (std::size_t k = i + 1; k < j; ++k) {
          const double c = std::max({cost_[i * n + k], cost_[k * n + j], own});
          if (c < cost_[i * n + j] && face_ok(i, k, j)) cost_[i * n + j] = c, split_[i * n + j] = k;
        }
      }
    }
    if (!(cost_[n - 1] < kNone)) return false;
    chosen_.clear();
    emit(0, n - 1);
    return true;
  }

  void emit(std::size_t i, std::size_t j) {
    if (j <= i + 1) return;
    const std::size_t k = split_[i * ring_.size() + j];
    chosen_.push_back({i, k, j});
    emit(i, k);
    emit(k, j);
  }

  TriMesh& mesh_;
  const TriangleList& list_;
  const RingAlignOptions& o_;
  double min_dot_;
  std::vector<VertexHandle> ring_;
  OpenMesh::Vec3d normal_;
  std::vector<double> cost_;
  std::vector<std::size_t> split_;
  std::vector<std::array<std::size_t, 3>> chosen_;
  std::size_t failed_adds_ = 0;
};

// Returns how many new faces OpenMesh refused (a hole; none expected: new diagonals are never existing edges).
std::size_t remove_off_level(TriMesh& mesh, const TriangleList& list, const Levels& levels, const RingAlignOptions& o) {
  OffLevelRemover remover(mesh, list, o);
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto v : mesh.vertices()) {
      if (!mesh.status(v).deleted() && levels.level[v.idx()] == kOffLevel) remover.remove(v);
    }
  }
  return remover.failed_adds();
}

// STEP 4: along-level edges far shorter than the interval merged (the survivor stays on the level).
void merge_short_steps(TriMesh& mesh, TriangleList& list, const Levels& levels, const RingAlignOptions& o) {
  const CollapseRules rules{o.ring_step_ratio, o.max_ratio, o.max_normal_change_deg, o.boundary_tolerance_mm};
  EdgeCollapser collapser(mesh, list, rules);
  for (const auto edge : mesh.edges()) {
    if (mesh.status(edge).deleted()) continue;
    const auto h = mesh.halfedge_handle(edge, 0);
    const int a = levels.level[mesh.from_vertex_handle(h).idx()], b = levels.level[mesh.to_vertex_handle(h).idx()];
    if (a < 0 || a != b) continue;
    if (!collapser.try_collapse(h)) collapser.try_collapse(mesh.opposite_halfedge_handle(h));
  }
}

}  // namespace

RingAlignResult align_to_boundary_rings(TriangleList& list, const RingAlignOptions& options) {
  RingAlignResult result;
  TriangleList sliced;
  Levels levels;
  {
    TriMesh mesh;
    if (build_tri_mesh(list, &mesh) > 0) return result;
    levels = classify(mesh, list, options);
  }
  result.vertices_before = list.vertex_count();
  sliced = list;  // every vertex with its attributes; the triangles are made anew
  sliced.triangles.clear();
  Slicer slicer(list, levels, options.ring_spacing, sliced);
  for (const auto& tri : list.triangles) slicer.slice(tri);
  result.crossings = slicer.crossings();

  TriMesh mesh;
  if (build_tri_mesh(sliced, &mesh) > 0) return RingAlignResult{};  // slicing never should; keep the input
  result.faces_refused = remove_off_level(mesh, sliced, levels, options);
  merge_short_steps(mesh, sliced, levels, options);
  int highest = -1;
  for (const auto v : mesh.vertices()) {
    if (mesh.status(v).deleted() || mesh.valence(v) == 0) continue;
    highest = std::max(highest, levels.level[v.idx()]);
    if (levels.level[v.idx()] == kOffLevel) ++result.off_level_left;
  }
  result.levels = static_cast<std::size_t>(highest + 1);
  rebuild_list(mesh, sliced);
  list = std::move(sliced);
  result.vertices_after = list.vertex_count();
  return result;
}

}  // namespace engine
