#pragma once
// Distance from the boundary over the CL mesh, in units of the required interval: the field whose level sets
// become the spiral's rows (ring_align.h). Fast marching on the triangle mesh (Kimmel and Sethian 1998, the
// planar "unfolding" update): a vertex's value comes from a triangle whose two other corners are known, as the
// distance to a virtual source placed so that it lies at their values; where the front does not cross the
// opposite edge (obtuse corners) the update falls back to the edge path.
//
//            c  (value wanted)
//           / .
//          /   .          S: virtual source at |S a| = T_a, |S b| = T_b, across ab from c;
//         a-----b         T_c = |S c| when the segment S c crosses ab, else min(T_a + |ac|, T_b + |bc|)
//          .   /
//           . /
//            S
//
// Edge lengths are edge_measure (edge_collapse.h): max(contact, CL distance) / min(L_a, L_b), so one unit is
// one required interval wherever the interval varies. Sources: every boundary vertex (value 0). Vertices of a
// connected area without boundary keep +inf.
#include <vector>

#include "engine/core/tri_mesh.h"
#include "engine/subdivide/triangle_list.h"

namespace engine {

/// Per vertex of `list` (which `mesh` was built from, vertex i = vertex i): the distance to the nearest
/// boundary vertex in intervals. First-order accurate: on irregular meshes it is a few percent off the geodesic.
std::vector<double> boundary_distance_in_intervals(const TriMesh& mesh, const TriangleList& list);

}  // namespace engine
