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
//
// Principal curvatures (beyond Eq. 1): the paper takes one radius per contact point, which is exact only where
// the surface bends alike in every direction. On a saddle or the flank of a bump the mean H lies between a
// convex and a concave direction, and the interval it gives (Eq. 2) leaves up to twice h across rows that run
// along the concave direction. So the interval is judged by the most convex normal curvature
//
//     k_max = H + sqrt(max(0, H^2 - K)),   k_min = H - sqrt(max(0, H^2 - K))      (K: Gaussian curvature)
//
// with K the angle deficit (2 pi - sum of the corner angles) over the same mixed area (Meyer et al. 2003), and
// whether the ball fits a hollow by the most concave one, k_min. On a sphere k_max = k_min = H (no change).
#include <string>
#include <vector>

#include "engine/core/tri_mesh.h"

namespace engine {

/// Which curvature the interval is judged by: the most convex principal curvature (default), or Eq. 1's mean.
enum class CurvatureMeasure { principal, mean };

/// Parses "principal" | "mean"; InputError naming the value otherwise.
CurvatureMeasure parse_curvature_measure(const std::string& name);

/// The name parse_curvature_measure accepts.
std::string curvature_measure_name(CurvatureMeasure measure);

/// Signed principal curvatures of a vertex (1/mm, > 0 convex): most_convex >= most_concave.
struct PrincipalCurvatures {
  double most_convex_per_mm = 0;
  double most_concave_per_mm = 0;
};

/// Signed mean curvature H (1/mm, > 0 convex) per vertex index; `normals` as from angle_weighted_normals.
std::vector<double> mean_curvature_per_mm(const TriMesh& mesh, const std::vector<OpenMesh::Vec3d>& normals);

/// k_max and k_min per vertex index from H (Eq. 1) and the angle-deficit K; boundary (and area-less) vertices
/// take the mean of their known neighbours ring by ring, as mean_curvature_per_mm does; a part with no interior
/// vertex uses the largest and smallest normal curvature of its edges.
///
/// `patch_mm`: the width over which the curvature is judged. Where it spans more than an edge, H and K are
/// taken from the sums of the terms over a weighted patch about that wide (at most about 6 edges across on a
/// dense mesh): the sums telescope, so a ripple shorter than the patch (a scan's noise, which a ball wider than
/// it cannot follow and which would otherwise read as a tight bend and shrink the interval) cancels, while a
/// bend as wide as the patch is kept. 0: each vertex's own ring (Eq. 1 as the paper has it).
std::vector<PrincipalCurvatures> principal_curvatures_per_mm(const TriMesh& mesh,
                                                             const std::vector<OpenMesh::Vec3d>& normals,
                                                             double patch_mm = 0);

/// R = 1 / H (mm), +inf where |H| < 1e-12 1/mm.
double curvature_radius_mm(double mean_curvature_per_mm);

}  // namespace engine
