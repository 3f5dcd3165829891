#include "engine/geometry/curvature.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/parallel_for.h"

namespace engine {

namespace {

// The patch's lazy-walk steps at most (a dense mesh: about 4 edges across, the cost of a few face passes).
constexpr double kMostSpreadPasses = 32;

struct Accumulator {
  OpenMesh::Vec3d laplacian{0, 0, 0};  // sum_j (cot a_j + cot b_j) (Vj - Vi)
  double mixed_area = 0;
  double angle_sum = 0;  // corner angles at the vertex (the angle deficit's sum)
};

// One face's terms at its three corners (valid: a triangle with area).
struct FaceTerms {
  int corner[3] = {0, 0, 0};
  Accumulator at[3];
  bool valid = false;
};

FaceTerms face_terms(const TriMesh& mesh, TriMesh::FaceHandle face) {
  FaceTerms out;
  if (!triangle_corners(mesh, face, out.corner)) return out;
  const int* id = out.corner;
  const OpenMesh::Vec3d p[3] = {mesh.point(TriMesh::VertexHandle(id[0])), mesh.point(TriMesh::VertexHandle(id[1])),
                                mesh.point(TriMesh::VertexHandle(id[2]))};
  const double twice_area = OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
  if (!(twice_area > 1e-300)) return out;  // degenerate: no area, cotangents undefined
  double cot[3], dot[3];
  for (int k = 0; k < 3; ++k) {
    dot[k] = OpenMesh::dot(p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
    cot[k] = dot[k] / twice_area;  // |cross| is the same at every corner
  }
  const bool obtuse = dot[0] < 0 || dot[1] < 0 || dot[2] < 0;
  for (int k = 0; k < 3; ++k) {
    const int next = (k + 1) % 3, prev = (k + 2) % 3;
    const OpenMesh::Vec3d to_next = p[next] - p[k], to_prev = p[prev] - p[k];
    Accumulator& term = out.at[k];
    term.laplacian = cot[prev] * to_next + cot[next] * to_prev;
    term.angle_sum = std::atan2(twice_area, dot[k]);
    if (!obtuse) {
      term.mixed_area = (to_next.sqrnorm() * cot[prev] + to_prev.sqrnorm() * cot[next]) / 8;
    } else {
      term.mixed_area = dot[k] < 0 ? twice_area / 4 : twice_area / 8;
    }
  }
  out.valid = true;
  return out;
}

// Phase 1: each face's corner terms, computed on every core and added to its corners in face order (the same
// sums on any thread count): the cotangent Laplacian, the mixed Voronoi area and the angle sum.
std::vector<Accumulator> accumulate_cotangent_terms(const TriMesh& mesh) {
  std::vector<Accumulator> terms(mesh.n_vertices());
  common::parallel_compute_ordered_apply<FaceTerms>(
      mesh.n_faces(), [&](std::size_t f) { return face_terms(mesh, TriMesh::FaceHandle(static_cast<int>(f))); },
      [&](std::size_t, const FaceTerms& face) {
        if (!face.valid) return;
        for (int k = 0; k < 3; ++k) {
          Accumulator& term = terms[face.corner[k]];
          term.laplacian += face.at[k].laplacian;
          term.mixed_area += face.at[k].mixed_area;
          term.angle_sum += face.at[k].angle_sum;
        }
      });
  return terms;
}

// Edge normal curvatures 2 n.(Vi - Vj) / |Vi - Vj|^2 over the ring: {mean, largest, smallest} (fallback).
struct EdgeCurvatures {
  double mean = 0, largest = 0, smallest = 0;
};

EdgeCurvatures edge_curvatures(const TriMesh& mesh, TriMesh::VertexHandle vertex, const OpenMesh::Vec3d& normal) {
  EdgeCurvatures out;
  double sum = 0;
  int count = 0;
  for (const auto neighbour : mesh.vv_range(vertex)) {
    const OpenMesh::Vec3d d = mesh.point(vertex) - mesh.point(neighbour);
    const double length_sq = d.sqrnorm();
    if (!(length_sq > 0)) continue;
    const double k = 2 * OpenMesh::dot(normal, d) / length_sq;
    out.largest = count == 0 ? k : std::max(out.largest, k);
    out.smallest = count == 0 ? k : std::min(out.smallest, k);
    sum += k;
    ++count;
  }
  if (count > 0) out.mean = sum / count;
  return out;
}

// Eq. 1 from a cotangent Laplacian summed over `mixed_area` (> 0): |H|, signed against the normal.
double signed_mean(const OpenMesh::Vec3d& laplacian, double mixed_area, const OpenMesh::Vec3d& normal) {
  const double magnitude = laplacian.norm() / (4 * mixed_area);
  return OpenMesh::dot(laplacian, normal) < 0 ? magnitude : -magnitude;
}

// Eq. 1 at an interior vertex with area.
bool interior_mean(const TriMesh& mesh, TriMesh::VertexHandle vertex, const Accumulator& term,
                   const OpenMesh::Vec3d& normal, double& mean) {
  if (mesh.is_boundary(vertex) || !(term.mixed_area > 0)) return false;
  mean = signed_mean(term.laplacian, term.mixed_area, normal);
  return true;
}

// Unknown vertices take the mean of their known neighbours, ring by ring outwards from the known ones (at
// most 16 rings). Returns the vertices still unknown.
std::vector<int> fill_from_known_neighbours(const TriMesh& mesh, std::vector<std::vector<double>*> channels,
                                            std::vector<char> known) {
  std::vector<int> pending;
  for (const auto vertex : mesh.vertices()) {
    if (!known[vertex.idx()]) pending.push_back(vertex.idx());
  }
  for (int ring = 0; ring < 16 && !pending.empty(); ++ring) {
    std::vector<int> still_pending;
    std::vector<std::pair<int, std::vector<double>>> found;
    for (const int i : pending) {
      std::vector<double> sum(channels.size(), 0);
      int count = 0;
      for (const auto neighbour : mesh.vv_range(TriMesh::VertexHandle(i))) {
        if (!known[neighbour.idx()]) continue;
        for (std::size_t c = 0; c < channels.size(); ++c) sum[c] += (*channels[c])[neighbour.idx()];
        ++count;
      }
      if (count == 0) {
        still_pending.push_back(i);
        continue;
      }
      for (double& value : sum) value /= count;
      found.emplace_back(i, std::move(sum));
    }
    if (found.empty()) break;
    for (const auto& [i, values] : found) {
      for (std::size_t c = 0; c < channels.size(); ++c) (*channels[c])[i] = values[c];
      known[i] = 1;
    }
    pending.swap(still_pending);
  }
  return pending;
}

// The vertices' neighbours in one flat array (vertex i's are neighbours[first[i] .. first[i + 1])).
struct Adjacency {
  std::vector<std::size_t> first;
  std::vector<int> neighbours;
  double mean_edge_mm = 0;
};

Adjacency adjacency(const TriMesh& mesh) {
  const std::size_t n = mesh.n_vertices();
  const auto live = [&](std::size_t i) {
    return !mesh.has_vertex_status() || !mesh.status(TriMesh::VertexHandle(static_cast<int>(i))).deleted();
  };
  std::vector<std::size_t> valence(n, 0);
  std::vector<double> length_mm(n, 0);
  common::parallel_for(n, [&](std::size_t i, unsigned) {
    if (!live(i)) return;
    const TriMesh::VertexHandle vertex(static_cast<int>(i));
    for (const auto neighbour : mesh.vv_range(vertex)) {
      ++valence[i];
      length_mm[i] += (mesh.point(neighbour) - mesh.point(vertex)).norm();
    }
  });
  Adjacency out;
  out.first.assign(n + 1, 0);
  double length_sum = 0;  // in vertex order: the same sum on any number of threads
  for (std::size_t i = 0; i < n; ++i) {
    out.first[i + 1] = out.first[i] + valence[i];
    length_sum += length_mm[i];
  }
  out.neighbours.resize(out.first[n]);
  common::parallel_for(n, [&](std::size_t i, unsigned) {
    if (!live(i)) return;
    std::size_t k = out.first[i];
    for (const auto neighbour : mesh.vv_range(TriMesh::VertexHandle(static_cast<int>(i))))
      out.neighbours[k++] = neighbour.idx();
  });
  if (!out.neighbours.empty()) out.mean_edge_mm = length_sum / static_cast<double>(out.neighbours.size());
  return out;
}

// What a patch sums: the cotangent Laplacian, the mixed area and the angle deficit of its interior vertices.
struct PatchTerms {
  OpenMesh::Vec3d laplacian{0, 0, 0};
  double mixed_area = 0;
  double deficit = 0;
};

// Phase 2 at a scale: each vertex's terms spread over its neighbourhood by `passes` steps of a lazy walk
// (half stays, half goes to the neighbours): a weighted patch of about sqrt(passes) edges across (twice
// its standard deviation). Within
// the patch the Laplacians of neighbouring vertices cancel along their shared edges and the angle deficits
// add up to the turning of the patch's rim (Gauss-Bonnet), so a ripple shorter than the patch cancels
// while a smooth bend is kept.
std::vector<PatchTerms> spread_terms(const TriMesh& mesh, const std::vector<Accumulator>& terms, const Adjacency& graph,
                                     int passes) {
  const std::size_t n = terms.size();
  std::vector<PatchTerms> now(n), next(n);
  for (const auto vertex : mesh.vertices()) {
    const int i = vertex.idx();
    if (mesh.is_boundary(vertex)) continue;  // half a ring: its terms are not a curvature
    now[i] = {terms[i].laplacian, terms[i].mixed_area, 2 * M_PI - terms[i].angle_sum};
  }
  for (int pass = 0; pass < passes; ++pass) {
    common::parallel_for(n, [&](std::size_t i, unsigned) {
      const std::size_t begin = graph.first[i], end = graph.first[i + 1];
      PatchTerms sum{now[i].laplacian * 0.5, now[i].mixed_area * 0.5, now[i].deficit * 0.5};
      if (end > begin) {
        const double share = 0.5 / static_cast<double>(end - begin);
        for (std::size_t k = begin; k < end; ++k) {
          const PatchTerms& q = now[static_cast<std::size_t>(graph.neighbours[k])];
          sum.laplacian += q.laplacian * share;
          sum.mixed_area += q.mixed_area * share;
          sum.deficit += q.deficit * share;
        }
      }
      next[i] = sum;
    });
    now.swap(next);
  }
  return now;
}

}  // namespace

double curvature_radius_mm(double mean_curvature_per_mm) {
  if (!(std::abs(mean_curvature_per_mm) >= 1e-12)) return std::numeric_limits<double>::infinity();
  return 1 / mean_curvature_per_mm;
}

CurvatureMeasure parse_curvature_measure(const std::string& name) {
  if (name == "principal") return CurvatureMeasure::principal;
  if (name == "mean") return CurvatureMeasure::mean;
  throw common::InputError("unknown curvature measure '" + name + "' (expected principal or mean)");
}

std::string curvature_measure_name(CurvatureMeasure measure) {
  return measure == CurvatureMeasure::principal ? "principal" : "mean";
}

std::vector<double> mean_curvature_per_mm(const TriMesh& mesh, const std::vector<OpenMesh::Vec3d>& normals) {
  const std::vector<Accumulator> terms = accumulate_cotangent_terms(mesh);
  const std::size_t n = mesh.n_vertices();
  std::vector<double> curvature(n, 0);
  std::vector<char> known(n, 0);
  // Phase 2: interior vertices by Eq. 1, signed against the vertex normal.
  for (const auto vertex : mesh.vertices()) {
    const int i = vertex.idx();
    known[i] = interior_mean(mesh, vertex, terms[i], normals[i], curvature[i]) ? 1 : 0;
  }
  // Phase 3: boundary (and area-less) vertices from their neighbours; a part without interior: its edges.
  for (const int i : fill_from_known_neighbours(mesh, {&curvature}, known))
    curvature[i] = edge_curvatures(mesh, TriMesh::VertexHandle(i), normals[i]).mean;
  return curvature;
}

std::vector<PrincipalCurvatures> principal_curvatures_per_mm(const TriMesh& mesh,
                                                             const std::vector<OpenMesh::Vec3d>& normals,
                                                             double patch_mm) {
  const std::vector<Accumulator> terms = accumulate_cotangent_terms(mesh);
  const std::size_t n = mesh.n_vertices();
  std::vector<double> convex(n, 0), concave(n, 0);
  std::vector<char> known(n, 0);
  // Phase 2: interior vertices: H by Eq. 1, K = angle deficit / mixed area, both over the vertex's patch
  // (its own ring when the patch is not wider than an edge); noise may make H^2 < K (umbilic).
  const Adjacency graph = patch_mm > 0 ? adjacency(mesh) : Adjacency{};
  // A vertex's own ring already spans about one edge, so the walk adds what is missing: passes such that
  // ring and walk together are patch_mm across (none on a mesh whose edges are near patch_mm already).
  const double edges_across = graph.mean_edge_mm > 0 ? patch_mm / graph.mean_edge_mm : 0;
  const double missing = std::floor(edges_across * edges_across - 1);
  const int passes = static_cast<int>(std::clamp(missing, 0.0, kMostSpreadPasses));
  const std::vector<PatchTerms> patch = spread_terms(mesh, terms, graph, passes);
  common::parallel_for(n, [&](std::size_t i, unsigned) {  // each vertex on its own
    const TriMesh::VertexHandle vertex(static_cast<int>(i));
    if ((mesh.has_vertex_status() && mesh.status(vertex).deleted()) || mesh.is_boundary(vertex) ||
        !(patch[i].mixed_area > 0))
      return;
    const double mean = signed_mean(patch[i].laplacian, patch[i].mixed_area, normals[i]);
    const double gaussian = patch[i].deficit / patch[i].mixed_area;
    const double spread = std::sqrt(std::max(0.0, mean * mean - gaussian));
    convex[i] = mean + spread;
    concave[i] = mean - spread;
    known[i] = 1;
  });
  // Phase 3: as for the mean.
  for (const int i : fill_from_known_neighbours(mesh, {&convex, &concave}, known)) {
    const EdgeCurvatures edges = edge_curvatures(mesh, TriMesh::VertexHandle(i), normals[i]);
    convex[i] = edges.largest;
    concave[i] = edges.smallest;
  }
  std::vector<PrincipalCurvatures> out(n);
  common::parallel_for(
      n,
      [&](std::size_t i, unsigned) {
        out[i] = {convex[i], concave[i]};
      },
      4096);
  return out;
}

}  // namespace engine
