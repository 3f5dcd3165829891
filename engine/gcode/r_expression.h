#pragma once
// Arithmetic on R parameters as the 802D programs it (802D Programming and Operating, "Arithmetic parameters
// R"): R0..R299 hold numbers; a block assigns them (R1=5 R2=R1*2+3) and an address takes one as its value
// with "=" (X=R1, Z=-R3+1.5, F=R4*100).
//
//   expression := term {(+|-) term}
//   term       := factor {(*|/) factor}
//   factor     := [+|-] (number | R<n> | (expression) | FUNCTION(expression[, expression]))
//   FUNCTION   := SIN COS TAN ASIN ACOS ATAN2 SQRT POT ABS TRUNC LN EXP   (angles in degrees)
//
// The parser checks the syntax (parse_r_expression) and keeps the text; the modal state evaluates it with
// the R values in force when the block runs (evaluate_r_expression), so the same block means what it means
// on the control wherever it is read.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace engine {

inline constexpr std::size_t kRParameterCount = 300;  // R0..R299
using RParameters = std::array<double, kRParameterCount>;

/// Where an expression ends in `text` from `start`, or why it is malformed.
struct RExpressionScan {
  std::size_t end = 0;       // index just past the expression (at a blank, ';' or the end of the line)
  std::string error;         // empty: well formed
  std::size_t error_at = 0;  // index of the offending character
};

/// Checks the syntax of the expression at text[start..]: it ends at a blank, ';' or the end of `text`.
RExpressionScan parse_r_expression(std::string_view text, std::size_t start);

/// The value of a well-formed expression with `r` in force; nullopt with *why set on a domain error
/// (division by zero, SQRT of a negative, an R index beyond R299, a result that is not finite).
std::optional<double> evaluate_r_expression(std::string_view expression, const RParameters& r, std::string* why);

}  // namespace engine
