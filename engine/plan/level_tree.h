#pragma once
// The levels of the spiral strategy as a forest (spiral_planner.h): every loop of level k + 1 hangs under the
// loop of level k that most of its points are nearest to; the boundary loops (level 0) are the roots. A
// chain is a run of loops each the only child of the one before: it is cut as one continuous spiral. Where
// the field splits (two bosses, a saddle) a loop has several children and each starts a chain of its own;
// where two fronts merge, the loop hangs under one of them and the other's chain ends there.
//
//   level 0        A           chains: A-B-C, then D-E and F (C has two children, so its chain ends there)
//   level 1        B
//   level 2        C
//   level 3     D     F
//   level 4     E
#include <cstdint>
#include <vector>

#include "engine/plan/contour_rows.h"

namespace engine {

struct LevelTree {
  std::vector<std::int32_t> parent;                  // per row; -1: a root (level 0, or no loop found outside)
  std::vector<std::vector<std::uint32_t>> children;  // per row, in row order
};

/// The forest of `rows` (closed loops with their levels, as level_rows returns them); `cell_mm` (about the
/// largest interval) bins the steps of each level for the nearest-loop questions.
LevelTree level_tree(const std::vector<ContourRow>& rows, double cell_mm);

/// The chains of `tree`, each its rows from the outermost to the innermost; the first row of a chain is a
/// root or a child of a loop with several children.
std::vector<std::vector<std::uint32_t>> level_chains(const LevelTree& tree);

}  // namespace engine
