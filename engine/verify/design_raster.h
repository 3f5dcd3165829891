#pragma once
// The design mesh rasterised onto a Z-map grid: its top surface, the highest mesh z above each cell centre,
// so machined - design is the error at that cell (positive: material left; negative: gouge).
//
//   for each triangle: the cells whose centres fall inside its XY projection (barycentric test with a 1e-9
//   tolerance so shared edges leave no cracks) get max(current, the triangle's plane at the centre).
// Known limits: triangles vertical in XY are skipped (their neighbours give the top); cells no triangle
// covers are NaN (outside the part; they do not count in the error statistics).
#include <vector>

#include "engine/core/tri_mesh.h"
#include "engine/verify/zmap.h"

namespace engine {

struct MeshBounds {
  double x_min_mm = 0, x_max_mm = 0, y_min_mm = 0, y_max_mm = 0, z_min_mm = 0, z_max_mm = 0;
};

/// Axis-aligned bounds of the mesh's vertices; throws common::InputError for a mesh without faces.
MeshBounds mesh_bounds(const TriMesh& design_mesh);

/// Highest design z at each cell centre of `grid` (index as ZMapGrid::index), NaN where nothing covers. With
/// `top_normal_z`, also the |z| component of the unit normal of the triangle that gives each cell its top (NaN
/// where nothing covers): cos of the slope, which turns a vertical error into one along the surface normal.
std::vector<double> rasterise_design(const TriMesh& design_mesh, const ZMapGrid& grid,
                                     std::vector<float>* top_normal_z = nullptr);

}  // namespace engine
