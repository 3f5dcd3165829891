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
    return "program name '" + std::string(name) + "' has " + std::to_string(name.size()) + " characters: at most " +
           std::to_string(max_chars) + " are allowed";
  }
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (i < 2 && std::isalpha(static_cast<unsigned char>(name[i])) == 0 && name_char(name[i])) {
      return "program name '" + std::string(name) + "' has '" + std::string(1, name[i]) + "' at position " +
             std::to_string(i + 1) + ": the first two characters must be letters";
    }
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
  // The first two characters must be letters: "3D_PART" -> "PR3D_PART", "A1" -> "PRA1".
  const auto letter = [&](std::size_t i) {
    return i < name.size() && std::isalpha(static_cast<unsigned char>(name[i])) != 0;
  };
  if (!letter(0) || !letter(1)) name = "PR" + name;
  if (max_chars < 2) max_chars = 2;
  if (name.size() > max_chars) name.resize(max_chars);
  return name;
}

std::string program_header_line(std::string_view name) { return "%_N_" + std::string(name) + "_MPF"; }

}  // namespace engine
