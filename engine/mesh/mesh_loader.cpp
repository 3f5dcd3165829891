#include "engine/mesh/mesh_loader.h"

#include <cstdio>
#include <string>

#include <spdlog/spdlog.h>
#include <tbb/task_group.h>

#include "common/phase_clock.h"
#include "common/error.h"
#include "engine/mesh/mesh_analysis.h"
#include "engine/mesh/mesh_assembly.h"
#include "engine/core/large_array.h"
#include "engine/mesh/mesh_file_reader.h"
#include "engine/mesh/soup_cleaning.h"
#include "engine/mesh/soup_orientation.h"

namespace engine {
namespace {

std::string at(Vec3 p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.4f, %.4f, %.4f)", p.x, p.y, p.z);
  return text;
}

class Warnings {
 public:
  Warnings(MeshReport& report, const std::string& source, bool log) : report_(report), source_(source), log_(log) {}
  void add(std::int64_t count, const std::string& what, Vec3 example) {
    if (count <= 0) return;
    const std::string line = source_ + ": " + std::to_string(count) + " " + what + ", first at " + at(example);
    if (log_) spdlog::warn("{}", line);
    report_.warnings.push_back(line);
  }

 private:
  MeshReport& report_;
  std::string source_;
  bool log_;
};

// Weld -> drop degenerate -> orient -> assemble -> analyse, filling the report (see mesh_loader.h).
LoadedMesh prepare_soup(TriangleSoup soup, std::int64_t triangles_in, std::int64_t dropped_by_reader,
                        std::int64_t merged_by_reader, const std::string& source, const MeshLoadOptions& options) {
  LoadedMesh loaded;
  common::PhaseClock clock(source);
  MeshReport& report = loaded.report;
  report.triangles_in = triangles_in;
  if (soup.triangles.empty()) throw common::InputError(source + ": empty mesh (no triangles)");
  soup_bounds(soup, report.bbox_min_mm, report.bbox_max_mm);
  report.weld_tolerance_mm = options.weld_tolerance_relative * distance(report.bbox_min_mm, report.bbox_max_mm);

  const CleaningResult cleaning = clean_soup(soup, report.weld_tolerance_mm);
  clock.lap("weld and clean");
  if (options.vertex_limit > 0 && soup.points_mm.size() > options.vertex_limit)
    throw common::InputError(source + ": " + std::to_string(soup.points_mm.size()) + " vertices after welding (" +
                             std::to_string(triangles_in) + " triangles) exceed vertex_limit " +
                             std::to_string(options.vertex_limit) + " (machine profile [job] vertex_limit)");
  report.welded_vertices = cleaning.welded_vertices + merged_by_reader;
  report.degenerate_dropped = cleaning.degenerate_dropped + cleaning.duplicates_dropped + dropped_by_reader;
  if (soup.triangles.empty())
    throw common::InputError(source + ": no non-degenerate triangle (all " + std::to_string(triangles_in) +
                             " have zero area or repeated corners)");
  Warnings warnings(report, source, options.log_warnings);
  warnings.add(cleaning.degenerate_dropped, "degenerate (zero-area) triangles dropped", cleaning.first_degenerate_mm);
  warnings.add(cleaning.duplicates_dropped, "duplicate triangles dropped", cleaning.first_duplicate_mm);
  if (dropped_by_reader > 0 && options.log_warnings)
    spdlog::warn("{}: {} degenerate triangles dropped while reading", source, dropped_by_reader);
  if (dropped_by_reader > 0)
    report.warnings.push_back(source + ": " + std::to_string(dropped_by_reader) +
                              " degenerate triangles dropped while reading");

  const OrientationResult orientation = orient_soup(soup);
  clock.lap("orient");
  report.faces_flipped = orientation.faces_flipped;
  report.non_manifold_edges = orientation.non_manifold_edges;
  warnings.add(orientation.non_manifold_edges, "non-manifold edges (more than two faces) split apart",
               orientation.first_non_manifold_mm);
  warnings.add(orientation.non_orientable_edges, "edges where the surface cannot be oriented consistently",
               orientation.first_non_orientable_mm);

  // The vertical ray tests need only the triangles: they run beside OpenMesh's assembly, one face at a time on
  // one core.
  std::vector<char> covered;
  tbb::task_group rays;
  rays.run([&] { covered = faces_covered_from_above(face_corners(soup)); });
  try {
    assemble_mesh_into(soup, loaded.mesh);
  } catch (...) {
    rays.wait();  // the task reads the soup: it must end before the soup goes
    throw;
  }
  rays.wait();
  soup = TriangleSoup{};  // its buffers go back for reuse (large_array.h)
  clock.lap("assemble");
  const MeshAnalysis analysis = analyse_mesh(loaded.mesh, &covered);
  clock.lap("analyse");
  report.non_manifold_vertices = analysis.non_manifold_vertices;
  report.components = analysis.components;
  report.boundary_loops = analysis.boundary_loops;
  report.faces_not_visible_from_top = analysis.faces_facing_down + analysis.faces_under_other_faces;
  warnings.add(analysis.non_manifold_vertices, "non-manifold vertices (faces meet only at the vertex)",
               analysis.first_non_manifold_vertex_mm);
  warnings.add(report.faces_not_visible_from_top,
               "faces not visible from +Z (" + std::to_string(analysis.faces_facing_down) + " facing down, " +
                   std::to_string(analysis.faces_under_other_faces) +
                   " under other faces): a 3-axis cutter cannot reach them",
               analysis.first_hidden_face_mm);

  report.triangles_kept = static_cast<std::int64_t>(loaded.mesh.n_faces());
  report.vertices = static_cast<std::int64_t>(loaded.mesh.n_vertices());
  if (options.log_warnings) {
    spdlog::info(
        "{}: {} triangles in, {} kept, {} vertices ({} welded within {:.3g} mm), {} components, "
        "{} boundary loops, {} faces flipped",
        source, report.triangles_in, report.triangles_kept, report.vertices, report.welded_vertices,
        report.weld_tolerance_mm, report.components, report.boundary_loops, report.faces_flipped);
  }
  return loaded;
}

}  // namespace

LoadedMesh load_mesh(const std::filesystem::path& path, const MeshLoadOptions& options) {
  const std::string source = path.string();
  // The stages' freed buffers serve the next stage; none are kept after the load (success or not).
  struct ReleaseBuffers {
    ~ReleaseBuffers() { release_cached_large_buffers(); }
  } release;
  common::PhaseClock clock(source);
  SoupFile file = read_mesh_file(path, options.vertex_limit);
  clock.lap("read");
  return prepare_soup(std::move(file.soup), file.triangles_in, file.dropped_by_reader, file.merged_by_reader,
                      path.string(), options);
}

LoadedMesh prepare_mesh(const TriMesh& mesh, const std::string& source_name, const MeshLoadOptions& options) {
  TriangleSoup soup = soup_from_mesh(mesh);
  for (const Vec3& p : soup.points_mm)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw common::InputError(source_name + ": non-finite coordinate " + at(p));
  const auto triangles = static_cast<std::int64_t>(soup.triangles.size());
  return prepare_soup(std::move(soup), triangles, 0, 0, source_name, options);
}

}  // namespace engine
