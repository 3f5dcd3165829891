#pragma once
// A tiny built-in 5 x 7 bitmap font (digits, capital letters, a few signs) so the error-map PNG carries its
// own legend and scale without a font library. Lower case is drawn as capitals; unknown characters as '?'.
//
//   ".###."   each glyph is 7 rows of 5 columns ('#' = ink), drawn at an integer `scale` with one blank
//   "#...#"   column between glyphs: a glyph is 6 * scale pixels wide and 7 * scale pixels tall.
#include <string_view>

#include "engine/verify/rgb_image.h"

namespace engine {

/// Width in pixels of `text` drawn at `scale`.
int text_width_px(std::string_view text, int scale);

/// Draws `text` with its top-left corner at (x, y) in `colour`.
void draw_text(RgbImage& image, int x, int y, std::string_view text, Rgb colour, int scale);

}  // namespace engine
