#include "simulator/controller/wire_pacer.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace simulator {

WirePacer::WirePacer(double bytes_per_s, double burst_bytes)
    : bytes_per_s_(bytes_per_s), burst_bytes_(std::max(1.0, burst_bytes)) {
  if (!(bytes_per_s_ > 0)) throw common::InputError("wire: line rate must be positive");
}

void WirePacer::advance_to(double now_s) {
  if (last_s_ < 0) {
    last_s_ = now_s;
    return;
  }
  if (now_s <= last_s_) return;
  credit_bytes_ = std::min(burst_bytes_, credit_bytes_ + (now_s - last_s_) * bytes_per_s_);
  last_s_ = now_s;
}

std::size_t WirePacer::available() const { return static_cast<std::size_t>(credit_bytes_); }

double WirePacer::lateness_s(std::size_t k) const {
  return std::max(0.0, (credit_bytes_ - static_cast<double>(k)) / bytes_per_s_);
}

void WirePacer::consume(std::size_t bytes) {
  credit_bytes_ = std::max(0.0, credit_bytes_ - static_cast<double>(bytes));
}

void WirePacer::line_idle() { credit_bytes_ -= std::floor(credit_bytes_); }

double WirePacer::seconds_until(std::size_t bytes) const {
  const double missing = static_cast<double>(bytes) - credit_bytes_;
  return missing <= 0 ? 0.0 : missing / bytes_per_s_;
}

}  // namespace simulator
