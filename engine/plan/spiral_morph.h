#pragma once
// The ring-to-ring morph of the spiral strategy (spiral_planner.h): consecutive level loops of one chain are
// joined into one continuous path, each revolution running from level k to level k + 1 (as Bieterman and
// Sandstrom, and Held and Spielberger, make spirals from contour-parallel rings).
//
//   level k      o-----o-----o-----o-----o  (parameter w along it: 0 at its start, rising to 1 round it)
//                 \     \     \     \     \    f = the foot of q on level k (nearest point)
//   revolution    *      *      *      *     *   point = f + w (q - f): at w = 0 on level k, at w -> 1 on
//                   \      \      \      \      \                       level k + 1
//   level k + 1      q------q------q------q------q
//
// Every point of level k + 1 takes the parameter of its foot on level k, so two revolutions that meet along
// a level use the same w there and stand one level spacing apart all round: the revolution before lies
// (1 - w) of a strip outside the level, the one after w of the next strip inside it. The loop is restarted
// where that parameter wraps round (so a revolution ends where the next begins) and the parameter is made
// non-decreasing (progress never goes back). Points are not re-dropped here (the planner does).
#include <cstddef>
#include <vector>

#include "engine/plan/contour_rows.h"

namespace engine {

/// A closed loop of a chain from its start, with the parameter of each point: non-decreasing, in [0, 1).
struct SpiralRing {
  std::vector<ContourPoint> points;
  std::vector<double> param;
};

/// `loop` (closed, at least one point) restarted at `start`, its parameter the fraction of its CL length.
SpiralRing ring_from_start(const std::vector<ContourPoint>& loop, std::size_t start);

/// `inner` (a closed loop inside `outer`, same orientation or reversed) restarted where the parameter of its
/// feet on `outer` wraps, each point with that parameter (made non-decreasing); *feet gets the foot of every
/// point (CL point and contact on outer's steps), parallel to the result. `cell_mm` bins outer's steps
/// (about the level spacing). A reversed inner loop is turned round first.
SpiralRing inherit_ring(const SpiralRing& outer, const std::vector<ContourPoint>& inner, double cell_mm,
                        std::vector<ContourPoint>* feet);

/// The revolution onto `inner` from its feet: at each point q (in order) foot + w (q - foot), contact and
/// interval alike (the smaller interval of the two), w its parameter; it ends on inner's first point (w = 1).
std::vector<ContourPoint> morph_revolution(const SpiralRing& inner, const std::vector<ContourPoint>& feet);

}  // namespace engine
