#pragma once
// Per-vertex mean curvature by the cotangent formula (seed Eq. 1) with the mixed Voronoi area of Meyer et al.
// (2003), so obtuse triangles neither lose nor double-count area:
//
//        Vj           K(Vi) = 1 / (2 A_mixed) * sum_j (cot a_j + cot b_j) (Vj - Vi)  = -2 H n
//       /  \          |H|   = |sum_j (cot a_j + cot b_j) (Vj - Vi)| / (4 A_mixed)    (Eq. 1)
//  a_j /    \ b_j     R     = 1 / H, signed as in Sec. 2.2: R > 0 convex (K points against the normal),
//      ---Vi---               R < 0 concave, +inf where H vanishes (flat).
//
// Boundary vertices have half a ring, so Eq. 1 is wrong there: they take the mean signed H of their interior
// neighbours (propagated inwards ring by ring); a part with no interior vertex at all (a one-triangle-wide
// strip) uses the mean normal curvature of its edges, 2 n.(Vi - Vj) / |Vi - Vj|^2.
#include <vector>

#include "engine/mesh/tri_mesh.h"

namespace engine {

/// Signed mean curvature H (1/mm, > 0 convex) per vertex index; `normals` as from angle_weighted_normals.
std::vector<double> mean_curvature_per_mm(const TriMesh& mesh, const std::vector<OpenMesh::Vec3d>& normals);

/// R = 1 / H (mm), +inf where |H| < 1e-12 1/mm.
double curvature_radius_mm(double mean_curvature_per_mm);

}  // namespace engine
