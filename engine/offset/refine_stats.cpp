#include "engine/offset/refine_stats.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace engine {

void fill_edge_stats(const TriangleList& list, const TriMesh& offset_mesh, RefineStats* stats) {
  stats->offset_vertices = offset_mesh.n_vertices();
  stats->offset_edges = offset_mesh.n_edges();
  stats->offset_triangles = offset_mesh.n_faces();
  std::vector<double> ratios;
  ratios.reserve(offset_mesh.n_edges());
  std::size_t jumps = 0, long_left = 0;
  for (const auto edge : offset_mesh.edges()) {
    const auto heh = offset_mesh.halfedge_handle(edge, 0);
    const auto a = static_cast<std::uint32_t>(offset_mesh.from_vertex_handle(heh).idx());
    const auto b = static_cast<std::uint32_t>(offset_mesh.to_vertex_handle(heh).idx());
    const double ratio = edge_over_interval(list, a, b);
    if (ratio > 1 && !edge_is_long(list, a, b)) {
      ++jumps;
      continue;
    }
    if (ratio > 1) ++long_left;
    ratios.push_back(ratio);
  }
  stats->contact_jump_edges = jumps;
  stats->long_edges_left = long_left;
  if (!ratios.empty()) {
    const auto at = [&ratios](double q) {
      auto nth = ratios.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(ratios.size() - 1));
      std::nth_element(ratios.begin(), nth, ratios.end());
      return *nth;
    };
    stats->median_edge_over_interval = at(0.5);
    stats->p99_edge_over_interval = at(0.99);
    stats->max_edge_over_interval = *std::max_element(ratios.begin(), ratios.end());
  }
  stats->min_interval_mm =
      list.interval_mm.empty() ? 0 : *std::min_element(list.interval_mm.begin(), list.interval_mm.end());
}

double peak_memory_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      double kib = 0;
      fields >> kib;
      return kib / 1024;
    }
  }
  return 0;
}

std::string refine_stats_json(const RefineStats& s) {
  const nlohmann::ordered_json json = {{"triangles_in", s.triangles_in},
                                       {"offset_vertices", s.offset_vertices},
                                       {"offset_edges", s.offset_edges},
                                       {"offset_triangles", s.offset_triangles},
                                       {"max_edge_over_interval", s.max_edge_over_interval},
                                       {"p99_edge_over_interval", s.p99_edge_over_interval},
                                       {"median_edge_over_interval", s.median_edge_over_interval},
                                       {"min_interval_mm", s.min_interval_mm},
                                       {"normals_curvature_s", s.normals_curvature_s},
                                       {"offset_s", s.offset_s},
                                       {"coarsen_s", s.coarsen_s},
                                       {"remesh_s", s.remesh_s},
                                       {"subdivide_s", s.subdivide_s},
                                       {"exact_s", s.exact_s},
                                       {"mesh_and_stats_s", s.mesh_and_stats_s},
                                       {"total_s", s.total_s},
                                       {"peak_memory_mb", s.peak_memory_mb},
                                       {"paper_vs_exact_max_mm", s.paper_vs_exact_max_mm},
                                       {"offset_vs_exact_max_mm", s.offset_vs_exact_max_mm},
                                       {"concave_flags", s.concave_flags},
                                       {"vertices_added", s.vertices_added},
                                       {"vertices_removed", s.vertices_removed},
                                       {"remesh_vertices_in", s.remesh_vertices_in},
                                       {"remesh_vertices_out", s.remesh_vertices_out},
                                       {"ring_levels", s.ring_levels},
                                       {"ring_off_level_left", s.ring_off_level_left},
                                       {"generations", s.generations},
                                       {"unreachable_vertices", s.unreachable_vertices},
                                       {"contact_jump_edges", s.contact_jump_edges},
                                       {"long_edges_left", s.long_edges_left}};
  return json.dump();
}

void export_offset_ply(const RefinedOffset& refined, const std::filesystem::path& path) {
  std::ostringstream bytes;
  const bool ok = OpenMesh::IO::write_mesh(refined.offset_mesh, bytes, ".ply", OpenMesh::IO::Options::Binary);
  if (!ok) throw common::RuntimeError(path.string() + ": OpenMesh could not encode the offset mesh as PLY");
  common::write_file_atomically(path, bytes.str());
}

}  // namespace engine
