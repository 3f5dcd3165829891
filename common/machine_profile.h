#pragma once
// MachineProfile: the controller and machine a job runs on (config/machines/*.toml). Every key is
// documented in config/machines/siemens-802d.toml; values the notes mark UNVERIFIED live only there.
#include <filesystem>
#include <string>

namespace common {

struct AxisLimits {
  double min_mm = 0;
  double max_mm = 0;
};

// [dynamics] what the path interpolator may do: the time estimate and the simulator both use it.
struct MachineDynamics {
  double accel_x_mm_per_s2 = 1000;  // each axis' acceleration limit
  double accel_y_mm_per_s2 = 1000;
  double accel_z_mm_per_s2 = 1000;
  double corner_jump_ms = 10;          // G64: an axis' speed jump at a corner, as ms of its acceleration
  std::size_t look_ahead_blocks = 16;  // blocks the control plans ahead (it can brake within them)
};

struct MachineProfile {
  std::string name;  // shown in reports
  // [controller]
  std::size_t program_name_max_chars = 16;   // %_N_<NAME>_MPF (802D: 16, the first two letters)
  std::size_t block_length_max_chars = 200;  // characters without the line end (802D: 200)
  // [axes] travel limits of the tool tip in machine coordinates
  AxisLimits x, y, z;
  double max_feed_mm_per_min = 10000;
  double rapid_mm_per_min = 10000;
  double safe_z_mm = 10;  // program Z above which rapids clear the part and clamps
  MachineDynamics dynamics;
  // [receive_buffer] the control's reload buffer for "Execute from external"
  std::size_t buffer_size_bytes = 30720;    // the largest the family documents (828D): safe for resume
  std::size_t xoff_free_below_bytes = 120;  // send XOFF when fewer bytes than this are free
  std::size_t xon_free_above_bytes = 1024;  // send XON when more bytes than this are free again
  double data_timeout_s = 60;               // running and starved this long: alarm "reloading aborted"
  // [post] program writing rules for this control
  bool block_numbers = true;
  int block_number_start = 10;
  int block_number_step = 10;
  int decimals = 3;
  std::string safe_start_block = "G90 G17 G71 G94";
  std::string cancel_offsets_block = "G500";  // empty: no cancel block
  std::string path_mode = "G64";              // group 10 of the start block: G64, G641, G60 or off
  double smoothing_mm = 0;                    // G641's ADIS= (0: the chord tolerance)
  bool soft_acceleration = true;              // SOFT (jerk-limited) in the start block; false: the control's own
  // [job] defaults that flags override
  double feed_mm_per_min = 1500;
  double plunge_feed_mm_per_min = 300;
  double approach_clearance_mm = 1;  // with a known stock top: entries rapid down to this above it
  double spindle_rpm = 12000;
  double gouge_tolerance_mm = 0.002;
  double chord_tolerance_mm = 0.002;
  std::size_t vertex_limit = 5000000;  // local subdivision stops with an error beyond this
  std::string tool = "ball-r4";        // a tools/ profile name
};

/// Loads and validates a machine profile; every error names file, key and reason (InputError).
MachineProfile load_machine_profile(const std::filesystem::path& path);

/// The bundled default: config/machines/siemens-802d.toml.
MachineProfile default_machine_profile();

}  // namespace common
