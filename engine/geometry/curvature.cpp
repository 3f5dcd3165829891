#include "engine/geometry/curvature.h"

#include <cmath>
#include <limits>

namespace engine {

namespace {

struct Accumulator {
  OpenMesh::Vec3d laplacian{0, 0, 0};  // sum_j (cot a_j + cot b_j) (Vj - Vi)
  double mixed_area = 0;
};

// Phase 1: one pass over the faces adds each corner's cotangent terms and mixed Voronoi area.
std::vector<Accumulator> accumulate_cotangent_terms(const TriMesh& mesh) {
  std::vector<Accumulator> terms(mesh.n_vertices());
  for (const auto face : mesh.faces()) {
    int id[3], count = 0;
    for (const auto vertex : mesh.fv_range(face)) {
      if (count < 3) id[count] = vertex.idx();
      ++count;
    }
    if (count != 3) continue;
    const OpenMesh::Vec3d p[3] = {mesh.point(TriMesh::VertexHandle(id[0])), mesh.point(TriMesh::VertexHandle(id[1])),
                                  mesh.point(TriMesh::VertexHandle(id[2]))};
    const double twice_area = OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
    if (!(twice_area > 1e-300)) continue;  // degenerate: no area, cotangents undefined
    double cot[3], dot[3];
    for (int k = 0; k < 3; ++k) {
      dot[k] = OpenMesh::dot(p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
      cot[k] = dot[k] / twice_area;  // |cross| is the same at every corner
    }
    const bool obtuse = dot[0] < 0 || dot[1] < 0 || dot[2] < 0;
    for (int k = 0; k < 3; ++k) {
      const int next = (k + 1) % 3, prev = (k + 2) % 3;
      const OpenMesh::Vec3d to_next = p[next] - p[k], to_prev = p[prev] - p[k];
      Accumulator& term = terms[id[k]];
      term.laplacian += cot[prev] * to_next + cot[next] * to_prev;
      if (!obtuse) {
        term.mixed_area += (to_next.sqrnorm() * cot[prev] + to_prev.sqrnorm() * cot[next]) / 8;
      } else {
        term.mixed_area += dot[k] < 0 ? twice_area / 4 : twice_area / 8;
      }
    }
  }
  return terms;
}

// Edge-based fallback: mean over the ring of the normal curvature 2 n.(Vi - Vj) / |Vi - Vj|^2.
double mean_edge_curvature(const TriMesh& mesh, TriMesh::VertexHandle vertex, const OpenMesh::Vec3d& normal) {
  double sum = 0;
  int count = 0;
  for (const auto neighbour : mesh.vv_range(vertex)) {
    const OpenMesh::Vec3d d = mesh.point(vertex) - mesh.point(neighbour);
    const double length_sq = d.sqrnorm();
    if (!(length_sq > 0)) continue;
    sum += 2 * OpenMesh::dot(normal, d) / length_sq;
    ++count;
  }
  return count > 0 ? sum / count : 0;
}

}  // namespace

double curvature_radius_mm(double mean_curvature_per_mm) {
  if (!(std::abs(mean_curvature_per_mm) >= 1e-12)) return std::numeric_limits<double>::infinity();
  return 1 / mean_curvature_per_mm;
}

std::vector<double> mean_curvature_per_mm(const TriMesh& mesh, const std::vector<OpenMesh::Vec3d>& normals) {
  const std::vector<Accumulator> terms = accumulate_cotangent_terms(mesh);
  const std::size_t n = mesh.n_vertices();
  std::vector<double> curvature(n, 0);
  std::vector<char> known(n, 0);
  // Phase 2: interior vertices by Eq. 1, signed against the vertex normal.
  for (const auto vertex : mesh.vertices()) {
    const int i = vertex.idx();
    if (mesh.is_boundary(vertex) || !(terms[i].mixed_area > 0)) continue;
    const double magnitude = terms[i].laplacian.norm() / (4 * terms[i].mixed_area);
    curvature[i] = OpenMesh::dot(terms[i].laplacian, normals[i]) < 0 ? magnitude : -magnitude;
    known[i] = 1;
  }
  // Phase 3: boundary (and area-less) vertices take the mean of known neighbours, ring by ring inwards-out.
  std::vector<int> pending;
  for (const auto vertex : mesh.vertices()) {
    if (!known[vertex.idx()]) pending.push_back(vertex.idx());
  }
  for (int ring = 0; ring < 16 && !pending.empty(); ++ring) {
    std::vector<int> still_pending;
    std::vector<std::pair<int, double>> found;
    for (const int i : pending) {
      double sum = 0;
      int count = 0;
      for (const auto neighbour : mesh.vv_range(TriMesh::VertexHandle(i))) {
        if (known[neighbour.idx()]) {
          sum += curvature[neighbour.idx()];
          ++count;
        }
      }
      if (count > 0) {
        found.emplace_back(i, sum / count);
      } else {
        still_pending.push_back(i);
      }
    }
    if (found.empty()) break;
    for (const auto& [i, value] : found) {
      curvature[i] = value;
      known[i] = 1;
    }
    pending.swap(still_pending);
  }
  for (const int i : pending) {
    curvature[i] = mean_edge_curvature(mesh, TriMesh::VertexHandle(i), normals[i]);
  }
  return curvature;
}

}  // namespace engine
