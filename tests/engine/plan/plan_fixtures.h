#pragma once
// Test worlds for the planner that need no other stage: an analytic sphere (its exact ball drop and its exact
// offset mesh) and offset meshes made by moving height-field vertices along their normals.
#include <cmath>
#include <optional>
#include <vector>

#include "engine/mesh/height_field_mesh.h"
#include "engine/plan/cl_graph.h"
#include "engine/plan/tip_probe.h"
#include "engine/toolpath/tool_path.h"

namespace plan_test {

/// The sphere of radius R centred at (0, 0, -R) (the "dome" of height_field_mesh.h when R = 80).
class SphereProbe : public engine::TipProbe {
 public:
  SphereProbe(double sphere_radius_mm, double ball_radius_mm) : big_(sphere_radius_mm), r_(ball_radius_mm) {}
  std::optional<double> tip_z_mm(double x, double y) const override {
    const double rr = (big_ + r_) * (big_ + r_) - x * x - y * y;
    if (rr <= 0) return std::nullopt;
    return -big_ + std::sqrt(rr) - r_;
  }
  double radius_mm() const override { return r_; }

 private:
  double big_, r_;
};

/// Exact offset mesh of the sphere over `grid`: every grid vertex projected to the sphere and pushed out by r.
inline engine::TriMesh sphere_offset_mesh(const engine::GridSpec& grid, double sphere_radius_mm, double r,
                                          const engine::CellFilter& keep = {}) {
  const double big = sphere_radius_mm;
  auto mesh = engine::make_height_field_mesh(
      [big](double x, double y) { return std::sqrt(std::max(big * big - x * x - y * y, 0.0)) - big; }, grid, keep);
  for (auto vh : mesh.vertices()) {
    auto p = mesh.point(vh);
    const OpenMesh::Vec3d centre(0, 0, -big);
    const OpenMesh::Vec3d dir = (p - centre).normalized();
    mesh.set_point(vh, centre + dir * (big + r));
  }
  return mesh;
}

/// Flat plate z = 0 offset by r (a grid at z = r): the simplest offset mesh.
inline engine::TriMesh flat_offset_mesh(const engine::GridSpec& grid, double r, const engine::CellFilter& keep = {}) {
  return engine::make_height_field_mesh([r](double, double) { return r; }, grid, keep);
}

/// Longest edge of the mesh (mm).
inline double longest_edge_mm(const engine::CLGraph& g) {
  double longest = 0;
  for (engine::VertexId v = 0; v < g.vertex_count(); ++v)
    for (auto it = g.neighbours_begin(v); it != g.neighbours_end(v); ++it)
      longest = std::max(longest, engine::distance(g.cl_mm(v), g.cl_mm(*it)));
  return longest;
}

/// How many times each offset vertex appears as a move's cl_index.
inline std::vector<int> vertex_visits(const engine::ToolPath& path, std::size_t vertices) {
  std::vector<int> visits(vertices, 0);
  for (const auto& m : path.moves())
    if (m.cl_index >= 0) ++visits.at(static_cast<std::size_t>(m.cl_index));
  return visits;
}

}  // namespace plan_test
