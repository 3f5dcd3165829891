#include "dnc/flow/pacer.h"

#include <algorithm>
#include <cmath>

namespace dnc {

PacerSettings pacer_settings_for(double line_bytes_per_s, std::size_t after_xoff_budget) {
  constexpr double kReactionS = 0.0015;
  const double reaction_bytes = std::ceil(line_bytes_per_s * kReactionS);
  const double room = static_cast<double>(after_xoff_budget) - reaction_bytes;
  PacerSettings s;
  s.line_bytes_per_s = line_bytes_per_s;
  s.max_in_flight = static_cast<std::size_t>(std::clamp(room, 4.0, 24.0));
  s.chunk_bytes = std::max<std::size_t>(2, s.max_in_flight / 3);
  return s;
}

Pacer::Pacer(PacerSettings settings) : settings_(settings) {
  settings_.chunk_bytes = std::max<std::size_t>(1, std::min(settings_.chunk_bytes, settings_.max_in_flight));
}

double Pacer::modelled_in_flight(Clock::time_point now) const {
  if (line_free_at_ <= now) return 0.0;
  return std::chrono::duration<double>(line_free_at_ - now).count() * settings_.line_bytes_per_s;
}

std::size_t Pacer::allowance(Clock::time_point now, std::size_t driver_queued_bytes) const {
  const double queued = std::max(modelled_in_flight(now), static_cast<double>(driver_queued_bytes));
  const double room = static_cast<double>(settings_.max_in_flight) - std::ceil(queued - 1e-9);
  if (room <= 0) return 0;
  return std::min(settings_.chunk_bytes, static_cast<std::size_t>(room));
}

Pacer::Clock::time_point Pacer::next_fit(std::size_t bytes, Clock::time_point now) const {
  const double may_remain = static_cast<double>(settings_.max_in_flight) - static_cast<double>(bytes);
  const double excess = modelled_in_flight(now) - std::max(0.0, may_remain);
  if (excess <= 0) return now;
  const auto wait = std::chrono::duration<double>(excess / settings_.line_bytes_per_s);
  return now + std::chrono::duration_cast<Clock::duration>(wait) + std::chrono::microseconds(1);
}

void Pacer::on_written(std::size_t bytes, Clock::time_point now) {
  const auto start = std::max(line_free_at_, now);
  const auto send_time = std::chrono::duration<double>(static_cast<double>(bytes) / settings_.line_bytes_per_s);
  line_free_at_ = start + std::chrono::duration_cast<Clock::duration>(send_time);
}

}  // namespace dnc
