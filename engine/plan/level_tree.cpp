#include "engine/plan/level_tree.h"

#include <map>

#include "common/parallel_for.h"

namespace engine {

LevelTree level_tree(const std::vector<ContourRow>& rows, double cell_mm) {
  LevelTree tree;
  tree.parent.assign(rows.size(), -1);
  tree.children.resize(rows.size());
  std::map<std::uint32_t, CutStepBins> by_level;  // the steps of each level, to find the loop outside a point
  for (std::uint32_t r = 0; r < rows.size(); ++r) {
    auto it = by_level.try_emplace(rows[r].level, cell_mm).first;
    const auto& pts = rows[r].points;
    for (std::uint32_t i = 0; i < pts.size(); ++i) it->second.add({pts[i], pts[(i + 1) % pts.size()], r, i, false});
  }
  // Each row's parent on every core (the votes of a row are its own); the children are then listed in row order.
  common::parallel_for(
      rows.size(),
      [&](std::size_t r, unsigned) {
        if (rows[r].level == 0) return;
        const auto outside = by_level.find(rows[r].level - 1);
        if (outside == by_level.end()) return;
        std::map<std::uint32_t, std::size_t> votes;
        for (const ContourPoint& p : rows[r].points) {
          // A level lies one spacing (contact distance) from the one before: two rings of cells see it.
          const auto [reach, step] = outside->second.nearest(p, 2);
          if (step) ++votes[step->row];
        }
        std::size_t most = 0;
        for (const auto& [row, n] : votes)
          if (n > most) most = n, tree.parent[r] = static_cast<std::int32_t>(row);
      },
      1);
  for (std::uint32_t r = 0; r < rows.size(); ++r)
    if (tree.parent[r] >= 0) tree.children[tree.parent[r]].push_back(r);
  return tree;
}

std::vector<std::vector<std::uint32_t>> level_chains(const LevelTree& tree) {
  std::vector<std::vector<std::uint32_t>> chains;
  for (std::uint32_t r = 0; r < tree.parent.size(); ++r) {
    const std::int32_t p = tree.parent[r];
    if (p >= 0 && tree.children[p].size() == 1) continue;  // r continues its parent's chain
    std::vector<std::uint32_t> chain{r};
    while (tree.children[chain.back()].size() == 1) chain.push_back(tree.children[chain.back()].front());
    chains.push_back(std::move(chain));
  }
  return chains;
}

}  // namespace engine
