#include "engine/mesh/mesh_file_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>
#include <string>
#include <system_error>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include "common/atomic_file.h"
#include "common/error.h"
#include "engine/mesh/binary_stl_reader.h"
#include "engine/core/large_array.h"
#include "engine/mesh/soup_importer.h"
#include "engine/mesh/stl_check.h"

namespace engine {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_non_finite_word(std::string word) {
  if (!word.empty() && (word[0] == '+' || word[0] == '-')) word.erase(0, 1);
  std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return std::tolower(c); });
  return word == "nan" || word.starts_with("nan(") || word == "inf" || word == "infinity" || word == "1.#inf" ||
         word == "1.#qnan" || word == "1.#ind";
}

// Text readers stop or read zeros at "nan"/"inf", so such words are caught before parsing (line named).
void reject_non_finite_words(const std::filesystem::path& path, const std::string& ext) {
  const std::string text = common::read_file(path);
  if (std::find(text.begin(), text.begin() + std::min<std::size_t>(text.size(), 4096), '\0') !=
      text.begin() + std::min<std::size_t>(text.size(), 4096))
    return;  // binary (PLY binary): checked after reading
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (ext == ".obj" && !line.starts_with("v ")) continue;
    std::istringstream words(line.substr(0, line.find('#')));
    for (std::string word; words >> word;) {
      if (is_non_finite_word(word))
        throw common::InputError(path.string() + ":" + std::to_string(number) + ": non-finite coordinate '" + word +
                                 "'");
    }
    if (ext == ".ply" && line.starts_with("format binary")) return;
  }
}

// The file in one read into a buffer of its size (common::read_file grows a string stream: several copies of a
// 50 MB file).
LargeArray<char> read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!in || error) throw common::InputError(path.string() + ": cannot open for reading");
  LargeArray<char> bytes(static_cast<std::size_t>(size));
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    throw common::InputError(path.string() + ": read failed after " + std::to_string(in.gcount()) + " bytes");
  return bytes;
}

}  // namespace

SoupFile read_mesh_file(const std::filesystem::path& path, std::size_t vertex_limit) {
  const std::string name = path.string();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw common::InputError(name + ": no such file");
  if (std::filesystem::is_directory(path, error)) throw common::InputError(name + ": is a folder, not a mesh file");
  const std::string ext = lower_extension(path);
  if (ext != ".stl" && ext != ".obj" && ext != ".ply" && ext != ".off")
    throw common::InputError(name + ": unknown mesh format '" + ext + "' (use .stl, .obj, .ply or .off)");
  if (std::filesystem::file_size(path, error) == 0) throw common::InputError(name + ": empty file");

  std::int64_t stl_triangles = -1;
  if (ext == ".stl") {
    const std::int64_t header_triangles = binary_stl_header_triangles(path);
    // A surface has about half as many vertices as triangles (a closed genus-0 one exactly T/2 + 2, a disc
    // more), so the header alone shows a file too large before its triangles are read.
    if (vertex_limit > 0 && header_triangles >= 0 &&
        static_cast<std::uint64_t>(header_triangles / 2 + 2) > vertex_limit)
      throw common::InputError(name + ": binary STL of " + std::to_string(header_triangles) +
                               " triangles means about " + std::to_string(header_triangles / 2 + 2) +
                               " vertices, above vertex_limit " + std::to_string(vertex_limit) +
                               " (machine profile [job] vertex_limit)");
    const LargeArray<char> file_bytes = read_whole_file(path);
    const std::string_view bytes(file_bytes.data(), file_bytes.size());
    const StlCheck check = check_stl_bytes(bytes, name);
    stl_triangles = check.triangles;
    if (check.binary) {
      SoupFile file;
      file.dropped_by_reader = read_binary_stl(bytes, name, file.soup);
      const auto kept = static_cast<std::int64_t>(file.soup.triangles.size());
      file.merged_by_reader =
          std::max<std::int64_t>(0, 3 * kept - static_cast<std::int64_t>(file.soup.points_mm.size()));
      file.triangles_in = stl_triangles;
      if (file.triangles_in == 0) throw common::InputError(name + ": empty mesh (no triangles)");
      return file;
    }
  }
  reject_non_finite_words(path, ext);

  SoupImporter importer;
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::IOManager().read(name, importer, options))
    throw common::InputError(name + ": cannot read as a " + ext.substr(1) + " mesh (unreadable or malformed)");
  if (importer.bad_indices() > 0)
    throw common::InputError(name + ": " + std::to_string(importer.bad_indices()) +
                             " faces name a vertex that does not exist");

  SoupFile file;
  file.soup = std::move(importer.soup());
  for (std::size_t i = 0; i < file.soup.points_mm.size(); ++i) {
    const Vec3 p = file.soup.points_mm[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw common::InputError(name + ": non-finite coordinate in vertex " + std::to_string(i + 1));
  }
  file.triangles_in = static_cast<std::int64_t>(file.soup.triangles.size());
  if (ext == ".stl")
    file.merged_by_reader =
        std::max<std::int64_t>(0, 3 * file.triangles_in - static_cast<std::int64_t>(file.soup.points_mm.size()));
  if (stl_triangles > file.triangles_in) {
    file.dropped_by_reader = stl_triangles - file.triangles_in;
    file.triangles_in = stl_triangles;
  }
  if (file.triangles_in == 0) throw common::InputError(name + ": empty mesh (no triangles)");
  return file;
}

}  // namespace engine
