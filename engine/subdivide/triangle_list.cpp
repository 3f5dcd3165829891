#include "engine/subdivide/triangle_list.h"

#include <algorithm>

namespace engine {

std::uint32_t TriangleList::add_vertex(const OpenMesh::Vec3d& cl, const OpenMesh::Vec3d& contact, double interval,
                                       double radius, bool unreachable) {
  cl_points.push_back(cl);
  contacts.push_back(contact);
  interval_mm.push_back(interval);
  curvature_radius_mm.push_back(radius);
  concave_unreachable.push_back(unreachable ? 1 : 0);
  return static_cast<std::uint32_t>(cl_points.size() - 1);
}

namespace {

// The interval an edge is judged against: the smaller of its two ends'.
double edge_interval_mm(const TriangleList& list, std::uint32_t a, std::uint32_t b) {
  return std::min(list.interval_mm[a], list.interval_mm[b]);
}

double cl_length_mm(const TriangleList& list, std::uint32_t a, std::uint32_t b) {
  return (list.cl_points[a] - list.cl_points[b]).norm();
}

}  // namespace

double edge_over_interval(const TriangleList& list, std::uint32_t a, std::uint32_t b) {
  return (list.contacts[a] - list.contacts[b]).norm() / edge_interval_mm(list, a, b);
}

bool below_cl_floor(const TriangleList& list, std::uint32_t a, std::uint32_t b) {
  return cl_length_mm(list, a, b) <= kMinClEdgeOverInterval * edge_interval_mm(list, a, b);
}

bool edge_is_long(const TriangleList& list, std::uint32_t a, std::uint32_t b) {
  if (list.concave_unreachable[a] != 0 || list.concave_unreachable[b] != 0)
    return cl_length_mm(list, a, b) > edge_interval_mm(list, a, b);
  return edge_over_interval(list, a, b) > 1 && !below_cl_floor(list, a, b);
}

VertexTriangles build_vertex_triangles(const TriangleList& list) {
  VertexTriangles rows;
  rows.offsets.assign(list.vertex_count() + 1, 0);
  for (const auto& triangle : list.triangles) {
    for (const std::uint32_t v : triangle) ++rows.offsets[v + 1];
  }
  for (std::size_t i = 1; i < rows.offsets.size(); ++i) rows.offsets[i] += rows.offsets[i - 1];
  rows.triangles.resize(rows.offsets.back());
  std::vector<std::uint32_t> fill(rows.offsets.begin(), rows.offsets.end() - 1);
  for (std::uint32_t t = 0; t < list.triangles.size(); ++t) {
    for (const std::uint32_t v : list.triangles[t]) rows.triangles[fill[v]++] = t;
  }
  return rows;
}

std::size_t build_tri_mesh(const TriangleList& list, TriMesh* out) {
  TriMesh& mesh = *out;
  mesh.reserve(list.vertex_count(), list.triangles.size() * 3 / 2 + 16, list.triangles.size());
  for (const auto& point : list.cl_points) mesh.add_vertex(point);
  std::size_t refused = 0;
  for (const auto& triangle : list.triangles) {
    const auto face = mesh.add_face(TriMesh::VertexHandle(static_cast<int>(triangle[0])),
                                    TriMesh::VertexHandle(static_cast<int>(triangle[1])),
                                    TriMesh::VertexHandle(static_cast<int>(triangle[2])));
    if (!face.is_valid()) ++refused;
  }
  return refused;
}

}  // namespace engine
