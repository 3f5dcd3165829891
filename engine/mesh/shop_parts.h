#pragma once
// Parts as a shop gets them, for the benchmarks and tests: meshes that are not a regular grid.
//
//   cad-boss:  a plate 100 x 80 mm with a boss (radius 20 mm at its foot, 15 mm tall, 10 degree draft)
//              triangulated as STEP-to-STL exporters do: the plate as four fans from its corners to the
//              boss's foot circle (needle triangles up to 50 mm long and 2 mm wide), the wall as one strip,
//              the top as a fan from its centre.
//
//                 +-------------------+        the plate's fans:
//                 |  \ \ \   / / /    |        every triangle joins a plate corner (or an edge's middle)
//                 |    \ \ ( ) / /    |        to a segment of the foot circle
//                 |  / / /   \ \ \    |
//                 +-------------------+
//
//   closed-figure: a closed ellipsoid standing on its lowest point, 60 mm tall and 50 mm across: a solid
//              whose lower half overhangs (not visible from +Z).
#include <string>

#include "engine/core/tri_mesh.h"

namespace engine {

/// The cad-boss part with `segments` (>= 8, a multiple of 4) segments round the boss.
TriMesh make_cad_boss_mesh(int segments);

/// The closed-figure part with `segments` (>= 8) segments round it and half as many from pole to pole.
TriMesh make_closed_figure_mesh(int segments);

}  // namespace engine
