#include "engine/gcode/number_format.h"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <system_error>

namespace engine {

namespace {
// 10^d exactly (what std::pow(10.0, d) gives for these d), without a call per number written.
constexpr double kPowersOfTen[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
}  // namespace

double round_to_decimals(double value, int decimals) {
  const double scale = kPowersOfTen[std::clamp(decimals, 0, 9)];
  return std::round(value * scale) / scale;
}

std::string format_decimal(double value, int decimals) {
  decimals = std::clamp(decimals, 0, 9);
  const double rounded = round_to_decimals(value, decimals);
  if (rounded == 0 || !std::isfinite(rounded)) return "0";
  char buffer[400];  // %.9f of the largest double fits
  // to_chars in fixed form with a precision gives what printf's "%.*f" gives, without the locale and format
  // parsing (the writer calls this for every word of every block).
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, rounded, std::chars_format::fixed, decimals);
  if (error != std::errc()) return "0";
  std::string_view text(buffer, static_cast<std::size_t>(end - buffer));
  // Trailing zeros (and a bare '.') after the decimal point, then a leading "0" before '.'.
  if (text.find('.') != std::string_view::npos) {
    while (text.back() == '0') text.remove_suffix(1);
    if (text.back() == '.') text.remove_suffix(1);
  }
  std::string out;
  out.reserve(text.size());
  const bool negative = text.front() == '-';
  if (negative) {
    out.push_back('-');
    text.remove_prefix(1);
  }
  if (text.size() > 1 && text[0] == '0' && text[1] == '.') text.remove_prefix(1);
  out.append(text);
  return out;
}

std::string join(std::initializer_list<std::string_view> pieces) {
  std::size_t size = 0;
  for (auto p : pieces) size += p.size();
  std::string out;
  out.reserve(size);
  for (auto p : pieces) out.append(p);
  return out;
}

}  // namespace engine
