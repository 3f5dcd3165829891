#include "common/tool_profile.h"

#include "common/profile_reader.h"

namespace common {

ToolProfile load_tool_profile(const std::filesystem::path& path) {
  ProfileReader r(path);
  ToolProfile t;
  t.name = r.string("name");
  const auto shape = r.choice_or("shape", "ball", {"ball", "flat", "bullnose"});
  t.shape = shape == "flat" ? CutterShape::Flat : shape == "bullnose" ? CutterShape::BullNose : CutterShape::Ball;
  t.radius_mm = r.number("radius_mm", 0.01, 100);
  t.corner_radius_mm = r.number_or("corner_radius_mm", 0, 0, 100);
  if (t.shape == CutterShape::BullNose && (t.corner_radius_mm <= 0 || t.corner_radius_mm >= t.radius_mm))
    r.fail("corner_radius_mm", "a bull-nose cutter needs 0 < corner_radius_mm < radius_mm");
  t.flute_length_mm = r.number("flute_length_mm", 0.1, 500);
  t.max_rpm = r.number("max_rpm", 1, 200000);
  t.tool_number = static_cast<int>(r.integer_or("tool_number", 1, 1, 32000));
  t.offset_number = static_cast<int>(r.integer_or("offset_number", 1, 1, 9));
  r.finish();
  return t;
}

}  // namespace common
