#pragma once
// Compact fixed-point numbers for program words: rounded to `decimals`, trailing zeros and a leading "0"
// dropped, "-0" written as "0": 10.000 -> "10", -0.500 -> "-.5", 0.0004 (3 decimals) -> "0".
#include <initializer_list>
#include <string>
#include <string_view>

namespace engine {

/// `value` rounded half away from zero to `decimals` (0..9) places, in the compact form above.
std::string format_decimal(double value, int decimals);

/// `value` rounded to `decimals` places as a double (what a reader of format_decimal() gets back).
double round_to_decimals(double value, int decimals);

/// The pieces appended into one string (also sidesteps GCC 12's false -Wrestrict on "lit" + string&&).
std::string join(std::initializer_list<std::string_view> pieces);

}  // namespace engine
