#pragma once
// ToolProfile: a cutter (config/tools/*.toml). Ball-end cutters today; the Z-map's cutter profile
// interface takes flat and bull-nose shapes from the same fields.
#include <filesystem>
#include <string>

namespace common {

enum class CutterShape { Ball, Flat, BullNose };

struct ToolProfile {
  std::string name;
  CutterShape shape = CutterShape::Ball;
  double radius_mm = 4;         // ball radius (= half the diameter)
  double corner_radius_mm = 0;  // bull-nose only
  double flute_length_mm = 20;
  double max_rpm = 24000;
  int tool_number = 1;    // T word
  int offset_number = 1;  // D word
};

/// Loads and validates a tool profile; every error names file, key and reason (InputError).
ToolProfile load_tool_profile(const std::filesystem::path& path);

}  // namespace common
