#include "engine/gcode/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace engine {

double round_to_decimals(double value, int decimals) {
  const double scale = std::pow(10.0, std::clamp(decimals, 0, 9));
  return std::round(value * scale) / scale;
}

std::string format_decimal(double value, int decimals) {
  decimals = std::clamp(decimals, 0, 9);
  const double rounded = round_to_decimals(value, decimals);
  if (rounded == 0 || !std::isfinite(rounded)) return "0";
  char buffer[400];  // %.9f of the largest double fits
  const int n = std::snprintf(buffer, sizeof buffer, "%.*f", decimals, rounded);
  if (n <= 0 || n >= static_cast<int>(sizeof buffer)) return "0";
  std::string_view text(buffer, static_cast<std::size_t>(n));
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
