#include "engine/gcode/program_name.h"

#include <cctype>

namespace engine {
namespace {

bool name_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u < 0x80 && (std::isalnum(u) != 0 || c == '_');
}

}  // namespace

std::string program_name_problem(std::string_view name, std::size_t max_chars) {
  if (name.empty()) return "program name is empty";
  if (name.size() > max_chars) {
    return "program name '" + std::string(name) + "' has " + std::to_string(name.size()) +
           " characters: at most " + std::to_string(max_chars) + " are allowed";
  }
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (!name_char(name[i])) {
      const auto u = static_cast<unsigned char>(name[i]);
      const std::string shown = (u >= 0x20 && u < 0x7F) ? std::string(1, name[i]) : "byte " + std::to_string(u);
      return "program name '" + std::string(name) + "' has '" + shown + "' at position " + std::to_string(i + 1) +
             ": only letters, digits and '_' are allowed";
    }
  }
  return {};
}

std::string program_name_from_stem(std::string_view stem, std::size_t max_chars) {
  std::string name;
  for (char c : stem) {
    const auto u = static_cast<unsigned char>(c);
    name += name_char(c) ? static_cast<char>(std::toupper(u)) : '_';
  }
  if (name.empty()) name = "PROGRAM";
  if (std::isdigit(static_cast<unsigned char>(name[0])) != 0) name = "P" + name;
  if (max_chars == 0) max_chars = 1;
  if (name.size() > max_chars) name.resize(max_chars);
  return name;
}

std::string program_header_line(std::string_view name) { return "%_N_" + std::string(name) + "_MPF"; }

}  // namespace engine
