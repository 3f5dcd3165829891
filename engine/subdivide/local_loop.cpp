#include "engine/subdivide/local_loop.h"

#include <cmath>
#include <string>

#include "common/error.h"

namespace engine {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
using Triangle = std::array<std::uint32_t, 3>;

// The triangle other than `self` that holds the directed edge b -> a (consistent orientation), or kNone.
// Sets *local_edge to that edge's index k in the neighbour (edge k runs from vertex k to vertex k + 1).
std::uint32_t neighbour_across(const TriangleList& list, const VertexTriangles& rows, std::uint32_t self,
                               std::uint32_t a, std::uint32_t b, int* local_edge) {
  for (std::uint32_t i = rows.offsets[a]; i < rows.offsets[a + 1]; ++i) {
    const std::uint32_t t = rows.triangles[i];
    if (t == self) continue;
    const Triangle& tri = list.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] == b && tri[(k + 1) % 3] == a) {
        *local_edge = k;
        return t;
      }
    }
  }
  return kNone;
}

// Phase 1: one odd vertex per long edge, in list order, positions from the generation's start.
std::vector<std::uint32_t> add_odd_vertices(TriangleList& list, const VertexTriangles& rows,
                                            const LongEdgeTest& is_long, const LocalLoopOptions& options) {
  const std::size_t triangle_count = list.triangles.size();
  std::vector<std::uint32_t> odd(triangle_count * 3, kNone);
  for (std::uint32_t t = 0; t < triangle_count; ++t) {
    for (int k = 0; k < 3; ++k) {
      if (odd[t * 3 + k] != kNone) continue;
      const Triangle tri = list.triangles[t];
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
      if (!is_long(a, b)) continue;
      if (list.vertex_count() >= options.vertex_limit) {
        throw common::InputError(
            "local subdivision needs more than vertex_limit = " + std::to_string(options.vertex_limit) +
            " offset vertices (machine profile [job] vertex_limit): raise it, or use a larger "
            "scallop height or a smaller ball");
      }
      int nb_edge = 0;
      const std::uint32_t nb = neighbour_across(list, rows, t, a, b, &nb_edge);
      OpenMesh::Vec3d cl = 0.5 * (list.cl_points[a] + list.cl_points[b]);
      OpenMesh::Vec3d cc = 0.5 * (list.contacts[a] + list.contacts[b]);
      if (nb != kNone && !options.midpoint_odd_vertices) {
        const std::uint32_t d = list.triangles[nb][(nb_edge + 2) % 3];
        cl = 0.375 * (list.cl_points[a] + list.cl_points[b]) + 0.125 * (list.cl_points[c] + list.cl_points[d]);
        cc = 0.375 * (list.contacts[a] + list.contacts[b]) + 0.125 * (list.contacts[c] + list.contacts[d]);
      }
      const std::uint32_t parent = list.interval_mm[a] <= list.interval_mm[b] ? a : b;
      const std::uint32_t id = list.add_vertex(cl, cc, list.interval_mm[parent], list.curvature_radius_mm[parent],
                                               list.concave_unreachable[a] != 0 || list.concave_unreachable[b] != 0);
      odd[t * 3 + k] = id;
      if (nb != kNone) odd[nb * 3 + nb_edge] = id;
    }
  }
  return odd;
}

// Phase 2: replace every split triangle by its pieces (Fig. 4), appended after the unsplit ones.
void split_triangles(TriangleList& list, const std::vector<std::uint32_t>& odd, std::vector<std::uint8_t>* touched) {
  std::vector<Triangle> kept, appended;
  kept.reserve(list.triangles.size());
  for (std::size_t t = 0; t < list.triangles.size(); ++t) {
    const Triangle v = list.triangles[t];
    const std::uint32_t m[3] = {odd[t * 3], odd[t * 3 + 1], odd[t * 3 + 2]};
    const int splits = (m[0] != kNone) + (m[1] != kNone) + (m[2] != kNone);
    if (splits == 0) {
      kept.push_back(v);
      continue;
    }
    for (const std::uint32_t corner : v) (*touched)[corner] = 1;
    if (splits == 3) {
      appended.push_back({v[0], m[0], m[2]});
      appended.push_back({m[0], v[1], m[1]});
      appended.push_back({m[2], m[1], v[2]});
      appended.push_back({m[0], m[1], m[2]});
    } else if (splits == 1) {
      const int s = m[0] != kNone ? 0 : (m[1] != kNone ? 1 : 2);
      appended.push_back({v[s], m[s], v[(s + 2) % 3]});
      appended.push_back({m[s], v[(s + 1) % 3], v[(s + 2) % 3]});
    } else {
      const int u = m[0] == kNone ? 0 : (m[1] == kNone ? 1 : 2);  // the edge left whole: p1 -> p2
      const std::uint32_t p0 = v[(u + 2) % 3], p1 = v[u], p2 = v[(u + 1) % 3];
      const std::uint32_t m0 = m[(u + 2) % 3], m2 = m[(u + 1) % 3];  // on p0-p1 and on p2-p0
      appended.push_back({p0, m0, m2});
      if ((list.cl_points[m0] - list.cl_points[p2]).sqrnorm() <= (list.cl_points[m2] - list.cl_points[p1]).sqrnorm()) {
        appended.push_back({m0, p1, p2});
        appended.push_back({m0, p2, m2});
      } else {
        appended.push_back({m0, p1, m2});
        appended.push_back({m2, p1, p2});
      }
    }
  }
  kept.insert(kept.end(), appended.begin(), appended.end());
  list.triangles.swap(kept);
}

// Phase 3: Eq. 6 (interior) or 1-6-1 (boundary) on every touched old vertex, from the generation's start.
void update_even_vertices(TriangleList& list, const std::vector<Triangle>& old_triangles, const VertexTriangles& rows,
                          std::size_t old_vertex_count, const std::vector<std::uint8_t>& touched) {
  std::vector<std::pair<std::uint32_t, std::array<OpenMesh::Vec3d, 2>>> updates;
  std::vector<std::pair<std::uint32_t, int>> ring;  // neighbour, number of triangles holding the edge
  for (std::uint32_t v = 0; v < old_vertex_count; ++v) {
    if (!touched[v]) continue;
    ring.clear();
    for (std::uint32_t i = rows.offsets[v]; i < rows.offsets[v + 1]; ++i) {
      const Triangle& tri = old_triangles[rows.triangles[i]];
      const int j = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
      for (const std::uint32_t w : {tri[(j + 1) % 3], tri[(j + 2) % 3]}) {
        bool found = false;
        for (auto& entry : ring) {
          if (entry.first == w) {
            ++entry.second;
            found = true;
          }
        }
        if (!found) ring.emplace_back(w, 1);
      }
    }
    int boundary = 0, complex = 0;
    OpenMesh::Vec3d boundary_cl(0, 0, 0), boundary_cc(0, 0, 0), sum_cl(0, 0, 0), sum_cc(0, 0, 0);
    for (const auto& [w, count] : ring) {
      sum_cl += list.cl_points[w];
      sum_cc += list.contacts[w];
      if (count == 1) {
        ++boundary;
        boundary_cl += list.cl_points[w];
        boundary_cc += list.contacts[w];
      } else if (count > 2) {
        ++complex;
      }
    }
    if (complex > 0 || ring.empty()) continue;
    if (boundary == 0) {
      const double n = static_cast<double>(ring.size());
      const double inner = 0.375 + 0.25 * std::cos(2 * M_PI / n);
      const double beta = (0.625 - inner * inner) / n;
      updates.push_back(
          {v, {(1 - n * beta) * list.cl_points[v] + beta * sum_cl, (1 - n * beta) * list.contacts[v] + beta * sum_cc}});
    } else if (boundary == 2) {
      updates.push_back(
          {v, {0.75 * list.cl_points[v] + 0.125 * boundary_cl, 0.75 * list.contacts[v] + 0.125 * boundary_cc}});
    }
  }
  for (const auto& [v, position] : updates) {
    list.cl_points[v] = position[0];
    list.contacts[v] = position[1];
  }
}

}  // namespace

std::size_t local_loop_generation(TriangleList& list, const LongEdgeTest& is_long, const LocalLoopOptions& options,
                                  std::vector<std::uint8_t>* moved) {
  const VertexTriangles rows = build_vertex_triangles(list);
  const std::size_t old_vertex_count = list.vertex_count();
  const std::vector<std::uint32_t> odd = add_odd_vertices(list, rows, is_long, options);
  const std::size_t added = list.vertex_count() - old_vertex_count;
  if (added == 0) return 0;
  std::vector<std::uint8_t> touched(list.vertex_count(), 0);
  std::vector<Triangle> old_triangles = list.triangles;
  split_triangles(list, odd, &touched);
  if (options.update_even_vertices) update_even_vertices(list, old_triangles, rows, old_vertex_count, touched);
  if (moved != nullptr) {
    moved->resize(list.vertex_count(), 0);
    for (std::size_t v = 0; v < list.vertex_count(); ++v) {
      if (v >= old_vertex_count || (options.update_even_vertices && touched[v])) (*moved)[v] = 1;
    }
  }
  return added;
}

LocalLoopResult local_loop_subdivide(TriangleList& list, const LocalLoopOptions& options,
                                     std::vector<std::uint8_t>* moved) {
  LocalLoopResult result;
  const LongEdgeTest is_long = [&list](std::uint32_t a, std::uint32_t b) { return edge_is_long(list, a, b); };
  while (true) {
    const std::size_t added = local_loop_generation(list, is_long, options, moved);
    if (added == 0) return result;
    result.vertices_added += added;
    if (++result.generations >= options.max_generations) {
      throw common::InputError("local subdivision did not converge within " + std::to_string(options.max_generations) +
                               " generations");
    }
  }
}

}  // namespace engine
