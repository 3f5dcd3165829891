#include "simulator/faults/fault_spec.h"

#include <charconv>
#include <cmath>

#include "common/error.h"

namespace simulator {
namespace {

const char* kForms = "drop-at-byte=N, reset-at-block=N, noise=P[@seed=S], hold-xoff-ms=T@block=N, power-off-at-block=N";

[[noreturn]] void bad(const std::string& spec, const std::string& why) {
  throw common::InputError("--fault '" + spec + "': " + why + " (forms: " + kForms + ")");
}

std::uint64_t parse_count(const std::string& spec, const std::string& text, std::uint64_t min) {
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    bad(spec, "'" + text + "' is not a whole number");
  if (value < min) bad(spec, "'" + text + "' must be at least " + std::to_string(min));
  return value;
}

double parse_real(const std::string& spec, const std::string& text, double min, double max) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    bad(spec, "'" + text + "' is not a number");
  }
  if (used != text.size() || !std::isfinite(value)) bad(spec, "'" + text + "' is not a number");
  if (value < min || value > max)
    bad(spec, "'" + text + "' must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return value;
}

// "key=value" -> value, when `part` starts with key=.
bool take(const std::string& part, const std::string& key, std::string& value) {
  if (part.rfind(key + "=", 0) != 0) return false;
  value = part.substr(key.size() + 1);
  return true;
}

}  // namespace

void add_fault(FaultPlan& plan, const std::string& spec) {
  const auto at = spec.find('@');
  const std::string head = spec.substr(0, at);
  const std::string tail = at == std::string::npos ? "" : spec.substr(at + 1);
  std::string value;
  if (take(head, "drop-at-byte", value)) {
    if (!tail.empty()) bad(spec, "takes no '@' part");
    plan.drop_at_byte = parse_count(spec, value, 1);
  } else if (take(head, "reset-at-block", value)) {
    if (!tail.empty()) bad(spec, "takes no '@' part");
    plan.reset_at_block = parse_count(spec, value, 1);
  } else if (take(head, "power-off-at-block", value)) {
    if (!tail.empty()) bad(spec, "takes no '@' part");
    plan.power_off_at_block = parse_count(spec, value, 1);
  } else if (take(head, "noise", value)) {
    plan.noise_probability = parse_real(spec, value, 0, 1);
    if (!tail.empty()) {
      std::string seed;
      if (!take(tail, "seed", seed)) bad(spec, "expected '@seed=S'");
      plan.noise_seed = parse_count(spec, seed, 0);
    }
  } else if (take(head, "hold-xoff-ms", value)) {
    FaultPlan::Hold hold;
    hold.duration_ms = parse_real(spec, value, 0, 3.6e6);
    std::string block;
    if (!take(tail, "block", block)) bad(spec, "expected '@block=N'");
    hold.block = parse_count(spec, block, 1);
    plan.holds.push_back(hold);
  } else {
    bad(spec, "unknown fault");
  }
}

FaultPlan parse_faults(const std::vector<std::string>& specs) {
  FaultPlan plan;
  for (const auto& s : specs) add_fault(plan, s);
  return plan;
}

NoiseInjector::NoiseInjector(double probability, std::uint64_t seed)
    : probability_(probability), state_(seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull) {}

std::uint64_t NoiseInjector::next() {
  // splitmix64: small, seeded, the same on every platform (std:: distributions are not).
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

char NoiseInjector::apply(char byte) {
  if (probability_ <= 0) return byte;
  const double u = static_cast<double>(next() >> 11) * 0x1.0p-53;
  if (u >= probability_) return byte;
  ++corrupted_;
  const int bit = static_cast<int>(next() % 7);  // 7-bit ASCII on the wire
  return static_cast<char>(byte ^ (1 << bit));
}

}  // namespace simulator
