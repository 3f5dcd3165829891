#pragma once
// A profile's text with a value changed and everything else (comments, order, the other tables) kept: the
// bundled profiles adapted by the benches and the tests (a small reload buffer, a short data timeout, even
// parity), which a parse and re-write would strip of the comments a user reads.
#include <string>

namespace common {

/// `toml` with the value of every line "KEY = ..." (the key at the start of the line) replaced by `value`, written
/// as TOML (a string with its quotes). Throws RuntimeError naming the key when no line sets it.
std::string with_toml_value(std::string toml, const std::string& key, const std::string& value);

}  // namespace common
