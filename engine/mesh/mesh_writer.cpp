#include "engine/mesh/mesh_writer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "common/error.h"

namespace engine {
namespace {

struct Faces {
  std::vector<std::array<int, 3>> corners;  // compact vertex numbers
  std::vector<TriMesh::Point> points;
};

// Live faces and the vertices they use, renumbered from 0 (deleted elements skipped).
Faces collect(const TriMesh& mesh) {
  Faces faces;
  std::vector<int> number(mesh.n_vertices(), -1);
  for (const auto face : mesh.faces()) {
    if (mesh.has_face_status() && mesh.status(face).deleted()) continue;
    std::array<int, 3> corner{};
    int k = 0;
    for (const auto vertex : mesh.fv_range(face)) {
      if (k == 3) break;
      int& slot = number[static_cast<std::size_t>(vertex.idx())];
      if (slot < 0) {
        slot = static_cast<int>(faces.points.size());
        faces.points.push_back(mesh.point(vertex));
      }
      corner[k++] = slot;
    }
    if (k == 3) faces.corners.push_back(corner);
  }
  return faces;
}

void put_f32(std::string& out, double value) {
  const float f = static_cast<float>(value);
  char bytes[4];
  std::memcpy(bytes, &f, 4);  // little-endian hosts only (x86-64, aarch64), as the STL format is
  out.append(bytes, 4);
}

std::string binary_stl(const Faces& faces) {
  std::string out(80, '\0');
  const std::string title = "spiraldnc binary STL (mm)";
  std::copy(title.begin(), title.end(), out.begin());
  const auto count = static_cast<std::uint32_t>(faces.corners.size());
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((count >> (8 * k)) & 0xff));
  out.reserve(84 + 50 * faces.corners.size());
  for (const auto& c : faces.corners) {
    const auto& a = faces.points[c[0]];
    const auto& b = faces.points[c[1]];
    const auto& d = faces.points[c[2]];
    TriMesh::Point n = OpenMesh::cross(b - a, d - a);
    const double length = n.norm();
    if (length > 0) n /= length;
    for (int k = 0; k < 3; ++k) put_f32(out, n[k]);
    for (const auto* p : {&a, &b, &d})
      for (int k = 0; k < 3; ++k) put_f32(out, (*p)[k]);
    out.append(2, '\0');
  }
  return out;
}

std::string ascii_ply(const Faces& faces) {
  std::string out = "ply\nformat ascii 1.0\ncomment spiraldnc mesh (mm)\nelement vertex " +
                    std::to_string(faces.points.size()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                    std::to_string(faces.corners.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  char line[128];
  for (const auto& p : faces.points) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    out += line;
  }
  for (const auto& c : faces.corners) {
    std::snprintf(line, sizeof line, "3 %d %d %d\n", c[0], c[1], c[2]);
    out += line;
  }
  return out;
}

std::string obj(const Faces& faces) {
  std::string out = "# spiraldnc mesh (mm)\n";
  char line[128];
  for (const auto& p : faces.points) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    out += line;
  }
  for (const auto& c : faces.corners) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", c[0] + 1, c[1] + 1, c[2] + 1);
    out += line;
  }
  return out;
}

}  // namespace

void write_mesh(const TriMesh& mesh, const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".stl" && ext != ".ply" && ext != ".obj")
    throw common::InputError(path.string() + ": cannot write mesh format '" + ext + "' (use .stl, .ply or .obj)");
  const Faces faces = collect(mesh);
  const std::string content = ext == ".stl" ? binary_stl(faces) : ext == ".ply" ? ascii_ply(faces) : obj(faces);
  common::write_file_atomically(path, content);
}

}  // namespace engine
