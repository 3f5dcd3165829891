#pragma once
// Test programs in the 802D dialect (header-only): a valid finishing-like program with ;RESUME comments.
#include <cstdio>
#include <string>

namespace dnc_test {

/// %_N_NAME_MPF header, safe start, tool, spindle, approach, `moves` G1 lines on a wavy zigzag (tip above
/// Z -1), a ";RESUME k" comment before every `resume_every`-th move (0: none), retract, M5, M30.
inline std::string finishing_program(int moves, int resume_every = 25) {
  std::string p = "%_N_TEST_MPF\n;$PATH=/_N_MPF_DIR\nG90 G17 G71 G94\nT1 D1\nS12000 M3\nG0 Z10\nG0 X0 Y0\nG1 Z0 F300\n";
  char line[96];
  for (int i = 0; i < moves; ++i) {
    if (resume_every > 0 && i % resume_every == 0) {
      std::snprintf(line, sizeof line, ";RESUME %d\n", i / resume_every);
      p += line;
    }
    const double x = (i % 40) * 1.25, y = (i / 40) * 0.8, z = -0.5 + 0.25 * ((i * 7) % 5) / 4.0;
    std::snprintf(line, sizeof line, i == 0 ? "G1 X%.3f Y%.3f Z%.3f F1500\n" : "X%.3f Y%.3f Z%.3f\n", x, y, z);
    p += line;
  }
  p += "G0 Z10\nM5\nM30\n";
  return p;
}

}  // namespace dnc_test
