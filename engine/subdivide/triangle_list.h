#pragma once
// TriangleList: the offset (CL) mesh as the local subdivision sees it (seed Sec. 2.3): vertices with their
// attributes in parallel arrays and an ordered list of triangles (indices, counter-clockwise seen from +Z).
#include <array>
#include <cstdint>
#include <vector>

#include "engine/core/tri_mesh.h"

namespace engine {

struct TriangleList {
  std::vector<OpenMesh::Vec3d> cl_points;   // ball centres, mm
  std::vector<OpenMesh::Vec3d> contacts;    // CC points on the design surface, mm
  std::vector<double> interval_mm;          // required interval L at the contact
  std::vector<double> curvature_radius_mm;  // signed R at the contact (+inf flat)
  std::vector<std::uint8_t> concave_unreachable;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::size_t vertex_count() const { return cl_points.size(); }
  /// Appends a vertex with all its attributes; returns its index.
  std::uint32_t add_vertex(const OpenMesh::Vec3d& cl, const OpenMesh::Vec3d& contact, double interval, double radius,
                           bool unreachable);
};

/// Length measure of the edge (a, b) against the required interval: contact distance / min(L_a, L_b).
/// The edge is "long" (must be split) when this exceeds 1 (the interval is measured between contact points).
double edge_over_interval(const TriangleList& list, std::uint32_t a, std::uint32_t b);

/// An edge whose CL points are closer than this fraction of the interval is never split, whatever its contact
/// distance: where the ball bridges a concave corner its contact jumps from wall to wall between CL points
/// arbitrarily close together, and no spacing removes the corner's residue (it is flagged, not hidden).
inline constexpr double kMinClEdgeOverInterval = 1.0 / 16;

/// True when the CL edge (a, b) is no longer than kMinClEdgeOverInterval of the smaller interval: never split.
bool below_cl_floor(const TriangleList& list, std::uint32_t a, std::uint32_t b);

/// True when the edge must be split: edge_over_interval > 1 and the CL edge is above the floor just named.
/// An edge with an end flagged concave_unreachable (the ball bridges a hollow narrower than itself, so its
/// contact jumps however close the CL points come) is judged by its CL length against the interval instead.
bool edge_is_long(const TriangleList& list, std::uint32_t a, std::uint32_t b);

/// Vertex -> incident triangles (compressed rows), rebuilt after each change of the triangle list.
struct VertexTriangles {
  std::vector<std::uint32_t> offsets;  // vertex_count + 1
  std::vector<std::uint32_t> triangles;
};
VertexTriangles build_vertex_triangles(const TriangleList& list);

/// Builds the OpenMesh mesh of the list into *mesh, which must be empty (vertex i of the list = vertex i of
/// the mesh). Triangles OpenMesh refuses (complex edges) are skipped and counted; returns that count.
std::size_t build_tri_mesh(const TriangleList& list, TriMesh* mesh);

}  // namespace engine
