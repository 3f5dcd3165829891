// The bundled profiles load, and each profile kind rejects a bad value with file, key and reason.
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "common/profile_locator.h"
#include "common/tool_profile.h"
#include "support/temp_dir.h"

namespace {

using namespace common;

std::string read_bundled(ProfileKind kind, const std::string& name) { return read_file(locate_profile(kind, name)); }

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

template <typename Load>
std::string rejection(Load load, const std::string& text) {
  test_support::TempDir dir;
  const auto path = dir.write("p.toml", text);
  try {
    load(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Profiles, BundledMachineProfileLoads) {
  const auto m = default_machine_profile();
  EXPECT_EQ(m.program_name_max_chars, 16u);  // 802D Programming and Operating, 08/2005
  EXPECT_EQ(m.block_length_max_chars, 200u);
  EXPECT_EQ(m.buffer_size_bytes, 30720u);  // the family's largest documented (828D): safe for resume
  EXPECT_EQ(m.path_mode, "G64");
  EXPECT_EQ(m.xoff_free_below_bytes, 120u);
  EXPECT_GT(m.x.max_mm, m.x.min_mm);
  EXPECT_EQ(m.tool, "ball-r4");
  EXPECT_EQ(m.approach_clearance_mm, 1.0);
}

TEST(Profiles, MachineRejectsApproachClearanceOutOfRange) {
  const auto text = replace_once(read_bundled(ProfileKind::Machine, "siemens-802d"), "approach_clearance_mm = 1.0",
                                 "approach_clearance_mm = 0.0");
  EXPECT_NE(rejection(load_machine_profile, text).find("job.approach_clearance_mm: 0 is out of range"),
            std::string::npos);
}

TEST(Profiles, MachineRejectsAPathModeThe802DDoesNotHave) {
  const std::string bundled = read_bundled(ProfileKind::Machine, "siemens-802d");
  const auto g65 = replace_once(bundled, "path_mode = \"G64\"", "path_mode = \"G65\"");
  const std::string why = rejection(load_machine_profile, g65);
  EXPECT_NE(why.find("post.path_mode"), std::string::npos) << why;
  EXPECT_NE(why.find("\"G65\""), std::string::npos) << why;
  const auto far = replace_once(bundled, "smoothing_mm = 0.0", "smoothing_mm = -1.0");
  EXPECT_NE(rejection(load_machine_profile, far).find("post.smoothing_mm"), std::string::npos);
}

TEST(Profiles, MachineDynamicsAreReadAndOutOfRangeValuesNamed) {
  const auto m = default_machine_profile();
  EXPECT_EQ(m.dynamics.accel_z_mm_per_s2, 1000.0);
  EXPECT_EQ(m.dynamics.look_ahead_blocks, 16u);
  const std::string bundled = read_bundled(ProfileKind::Machine, "siemens-802d");
  const auto still = replace_once(bundled, "accel_x_mm_per_s2 = 1000.0", "accel_x_mm_per_s2 = 0.0");
  EXPECT_NE(rejection(load_machine_profile, still).find("dynamics.accel_x_mm_per_s2"), std::string::npos);
  const auto blind = replace_once(bundled, "look_ahead_blocks = 16", "look_ahead_blocks = 0");
  EXPECT_NE(rejection(load_machine_profile, blind).find("dynamics.look_ahead_blocks"), std::string::npos);
  const auto slow = replace_once(bundled, "corner_jump_ms = 10.0", "corner_jump_ms = -1.0");
  EXPECT_NE(rejection(load_machine_profile, slow).find("dynamics.corner_jump_ms"), std::string::npos);
}

TEST(Profiles, BundledPortProfilesLoad) {
  const auto p = default_port_profile();
  EXPECT_EQ(p.baud, 19200);
  EXPECT_EQ(p.xon_char, 0x11);
  EXPECT_EQ(p.xoff_char, 0x13);
  EXPECT_EQ(p.handshake, Handshake::XonXoff);
  EXPECT_EQ(p.end_of_transmission_char, std::optional<unsigned char>(0x1A));
  EXPECT_DOUBLE_EQ(p.line_bytes_per_s(), 1920.0);
  const auto fast = load_port_profile(locate_profile(ProfileKind::Port, "802d-115200"));
  EXPECT_EQ(fast.baud, 115200);
}

TEST(Profiles, BundledToolProfilesLoad) {
  for (const char* name : {"ball-r1", "ball-r3", "ball-r4"}) {
    const auto t = load_tool_profile(locate_profile(ProfileKind::Tool, name));
    EXPECT_EQ(t.name, name);
    EXPECT_EQ(t.shape, CutterShape::Ball);
  }
}

TEST(Profiles, PortRejectsNonStandardBaud) {
  const auto text = replace_once(read_bundled(ProfileKind::Port, "802d-default"), "baud = 19200", "baud = 12345");
  EXPECT_NE(rejection(load_port_profile, text).find("line.baud: 12345 is not a standard baud rate"), std::string::npos);
}

TEST(Profiles, PortRejectsUnknownHandshake) {
  const auto text =
      replace_once(read_bundled(ProfileKind::Port, "802d-default"), "handshake = \"xonxoff\"", "handshake = \"dtr\"");
  EXPECT_NE(rejection(load_port_profile, text).find("line.handshake: 'dtr' is not one of"), std::string::npos);
}

TEST(Profiles, PortRejectsEqualXonXoff) {
  const auto text =
      replace_once(read_bundled(ProfileKind::Port, "802d-default"), "xoff_char = 0x13", "xoff_char = 0x11");
  EXPECT_NE(rejection(load_port_profile, text).find("xonxoff.xoff_char: must differ"), std::string::npos);
}

TEST(Profiles, PortRejectsUnknownKey) {
  const auto text = read_bundled(ProfileKind::Port, "802d-default") + "\n[extra]\nspeed = 1\n";
  EXPECT_NE(rejection(load_port_profile, text).find("extra.speed: unknown key"), std::string::npos);
}

TEST(Profiles, MachineRejectsInvertedAxis) {
  const auto text =
      replace_once(read_bundled(ProfileKind::Machine, "siemens-802d"), "x_max_mm = 300.0", "x_max_mm = -400.0");
  EXPECT_NE(rejection(load_machine_profile, text).find("axes.x_max_mm: must be greater than x_min_mm"),
            std::string::npos);
}

TEST(Profiles, MachineRejectsXonBelowXoff) {
  const auto text = replace_once(read_bundled(ProfileKind::Machine, "siemens-802d"), "xon_free_above_bytes = 1024",
                                 "xon_free_above_bytes = 100");
  EXPECT_NE(rejection(load_machine_profile, text).find("receive_buffer.xon_free_above_bytes"), std::string::npos);
}

TEST(Profiles, MachineRejectsWrongType) {
  const auto text = replace_once(read_bundled(ProfileKind::Machine, "siemens-802d"), "block_numbers = true",
                                 "block_numbers = \"yes\"");
  EXPECT_NE(rejection(load_machine_profile, text).find("post.block_numbers: expected true or false, found a string"),
            std::string::npos);
}

TEST(Profiles, MachineRejectsFeedAboveMachineMax) {
  const auto text = replace_once(read_bundled(ProfileKind::Machine, "siemens-802d"), "feed_mm_per_min = 1500.0",
                                 "feed_mm_per_min = 20000.0");
  EXPECT_NE(rejection(load_machine_profile, text).find("job.feed_mm_per_min: exceeds"), std::string::npos);
}

TEST(Profiles, ToolRejectsNegativeRadius) {
  const auto text = replace_once(read_bundled(ProfileKind::Tool, "ball-r4"), "radius_mm = 4.0", "radius_mm = -4.0");
  EXPECT_NE(rejection(load_tool_profile, text).find("radius_mm: -4 is out of range"), std::string::npos);
}

TEST(Profiles, ToolRejectsBullNoseWithoutCorner) {
  const auto text =
      replace_once(read_bundled(ProfileKind::Tool, "ball-r4"), "shape = \"ball\"", "shape = \"bullnose\"");
  EXPECT_NE(rejection(load_tool_profile, text).find("corner_radius_mm: a bull-nose cutter needs"), std::string::npos);
}

TEST(Profiles, LocatorRejectsUnknownName) {
  try {
    locate_profile(ProfileKind::Port, "no-such-port");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no ports profile named 'no-such-port'"), std::string::npos);
  }
}

}  // namespace
