#pragma once
// Faults for tests and demos (`sim --fault SPEC`, repeatable). Parsed here, acted on by the controller:
//   drop-at-byte=N            the line goes dead after N received bytes (master closed; the control runs on)
//   reset-at-block=N          control reset when block N is due: buffer cleared, program aborted, position kept
//   noise=P[@seed=S]          each received byte has one bit flipped with probability P (seeded, default S=1)
//   hold-xoff-ms=T@block=N    operator feed hold at block N: XOFF held and the axes stopped for T ms real time
//   power-off-at-block=N      the control dies when block N is due (line dead, nothing more is executed)
// Blocks are program lines counted from 1 (the header line is block 1), as in the trace and the report.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace simulator {

struct FaultPlan {
  std::optional<std::uint64_t> drop_at_byte;
  std::optional<std::size_t> reset_at_block;
  double noise_probability = 0;
  std::uint64_t noise_seed = 1;
  struct Hold {
    std::size_t block = 0;
    double duration_ms = 0;
  };
  std::vector<Hold> holds;
  std::optional<std::size_t> power_off_at_block;
};

/// Adds one --fault SPEC to `plan`; a malformed spec is an InputError quoting it and the accepted forms.
void add_fault(FaultPlan& plan, const std::string& spec);

/// All specs in order.
FaultPlan parse_faults(const std::vector<std::string>& specs);

/// Seeded byte corruption for noise=P: deterministic for a given seed and byte sequence.
class NoiseInjector {
 public:
  NoiseInjector(double probability, std::uint64_t seed);
  /// Returns `byte`, or `byte` with one bit flipped with the configured probability.
  char apply(char byte);
  std::uint64_t corrupted() const { return corrupted_; }
  bool enabled() const { return probability_ > 0; }

 private:
  std::uint64_t next();
  double probability_;
  std::uint64_t state_;
  std::uint64_t corrupted_ = 0;
};

}  // namespace simulator
