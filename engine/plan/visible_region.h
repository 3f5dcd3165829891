#pragma once
// The part of a design mesh a 3-axis ball can reach from +Z. A closed or partly overhanging solid (a CAD
// export) is planned on this region only; its outline becomes the spiral's first row.
//
//      visible from +Z:  ___/^^^\___        kept: faces facing up whose centre no other face covers from above
//      left out:            \___/  <- underside (facing down) and faces under an overhang
#include "engine/core/tri_mesh.h"

namespace engine {

struct VisibleRegion {
  TriMesh mesh;                  // the kept faces (vertices re-indexed, unused ones dropped); empty when whole
  bool whole = false;            // every face kept and every vertex used: the input itself is the region
  double area_in_mm2 = 0;        // total area of the input mesh
  double area_left_out_mm2 = 0;  // area of the faces dropped
  std::size_t faces_left_out = 0;

  /// The region's mesh: `mesh`, or the input when whole (not copied: a million faces take half a second).
  const TriMesh& mesh_of(const TriMesh& design_mesh) const { return whole ? design_mesh : mesh; }
};

/// Keeps the faces whose normal points up (n_z > min_normal_z) and whose centroid is not covered from above by
/// another face (vertical ray test over an XY bin grid). Known limit: a face partly under an overhang is kept
/// or dropped by its centroid alone.
VisibleRegion extract_visible_from_top(const TriMesh& design_mesh, double min_normal_z = 1e-6);

}  // namespace engine
