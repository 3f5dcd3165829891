#pragma once
// Exact mode: move CL points to where the ball really rests on the design mesh at their (x, y), so no CL
// point gouges. The (x, y) is kept; z and the contact point come from the CutterLocator (drop-cutter).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "engine/offset/cutter_locator.h"
#include "engine/subdivide/remesh.h"
#include "engine/subdivide/triangle_list.h"

namespace engine {

struct SnapStats {
  std::size_t snapped = 0;
  std::size_t unreachable = 0;  // (x, y) where the ball touches nothing: position kept, counted
  double max_move_mm = 0;       // largest distance a vertex moved (paper position -> exact)
};

/// Snaps every vertex v with (*only)[v] != 0 (every vertex when only is null); clears those flags.
/// Runs in parallel (the locator must be thread-safe). `paper_offset_floor`: the vertices are still at
/// vertex + r n with the normal pointing up, so the exact CL point is no lower (searched with locate_above,
/// less a 1e-6 mm margin).
SnapStats snap_to_exact(TriangleList& list, const CutterLocator& locator, std::vector<std::uint8_t>* only,
                        bool paper_offset_floor = false);

/// A SurfaceSampler that is also given a guess of the answer's CL height (a sampler may search less with it;
/// the answer must not depend on it). Must be safe to call from several threads at once.
using GuidedSampler = std::function<std::optional<SurfaceSample>(double x_mm, double y_mm, double guess_cl_z_mm)>;

/// Re-samples every vertex v with (*only)[v] != 0 (every vertex when only is null) at its (x, y), its present
/// CL height as the guess: CL point, contact, interval, curvature and flag all from `sampler`; a vertex the
/// sampler misses keeps its values and is counted unreachable. Runs in parallel.
SnapStats resample(TriangleList& list, const GuidedSampler& sampler, const std::vector<std::uint8_t>* only);

}  // namespace engine
