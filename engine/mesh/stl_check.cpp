#include "engine/mesh/stl_check.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <algorithm>
#include <system_error>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "common/atomic_file.h"
#include "common/error.h"

namespace engine {
namespace {

// An ASCII STL starts with "solid" and continues as text; binary files may also start with "solid" in
// their 80-byte header, so the bytes after it decide.
bool looks_ascii(std::string_view bytes) {
  std::size_t start = 0;
  while (start < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[start]))) ++start;
  if (bytes.compare(start, 5, "solid") != 0) return false;
  const std::size_t end = std::min(bytes.size(), start + 1024);
  for (std::size_t i = start; i < end; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c == 0 || (c < 32 && !std::isspace(c)) || c > 126) return false;
  }
  return bytes.find("facet", start) != std::string::npos || bytes.find("endsolid", start) != std::string::npos;
}

std::int64_t count_word(std::string_view text, const char* word) {
  std::int64_t count = 0;
  const std::size_t length = std::strlen(word);
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + length)) ++count;
  return count;
}

std::uint32_t read_u32_le(std::string_view bytes, std::size_t at) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data() + at);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

float read_f32_le(std::string_view bytes, std::size_t at) {
  const std::uint32_t bits = read_u32_le(bytes, at);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

}  // namespace

StlCheck check_stl_file(const std::filesystem::path& path) {
  return check_stl_bytes(common::read_file(path), path.string());
}

std::int64_t binary_stl_header_triangles(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string prefix(84 + 1024, '\0');
  in.read(prefix.data(), static_cast<std::streamsize>(prefix.size()));
  prefix.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  if (prefix.size() < 84 || looks_ascii(prefix)) return -1;
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  const std::uint64_t count = read_u32_le(prefix, 80);
  if (error || size != 84 + 50 * count) return -1;
  return static_cast<std::int64_t>(count);
}

StlCheck check_stl_bytes(std::string_view bytes, const std::string& name) {
  StlCheck check;
  if (looks_ascii(bytes)) {
    check.triangles = count_word(bytes, "endfacet");
    return check;
  }
  check.binary = true;
  if (bytes.size() < 84)
    throw common::InputError(name + ": truncated binary STL (" + std::to_string(bytes.size()) +
                             " bytes, the header alone is 84)");
  const std::uint64_t count = read_u32_le(bytes, 80);
  const std::uint64_t expected = 84 + 50 * count;
  if (expected != bytes.size())
    throw common::InputError(name + ": truncated or corrupt binary STL: header says " + std::to_string(count) +
                             " triangles (" + std::to_string(expected) + " bytes) but the file has " +
                             std::to_string(bytes.size()) + " bytes");
  for (std::uint64_t t = 0; t < count; ++t) {
    const std::size_t record = 84 + 50 * t;
    for (int k = 0; k < 9; ++k) {
      const float value = read_f32_le(bytes, record + 12 + 4 * k);
      if (!std::isfinite(value)) {
        std::ostringstream message;
        message << name << ": non-finite coordinate (" << value << ") in triangle " << t + 1;
        throw common::InputError(message.str());
      }
    }
  }
  check.triangles = static_cast<std::int64_t>(count);
  return check;
}

}  // namespace engine
