#include "engine/mesh/halfedge_builder.h"

#include <algorithm>
#include <atomic>
#include <vector>

#include "engine/mesh/soup_adjacency.h"

namespace engine {
namespace {

constexpr std::int64_t kNone = -1;

// Uses are numbered 3 t + side. STEP 1: each use's mate across its edge (kNone on the boundary), and whether
// it names the edge first; false if an edge has more than two uses or two running it the same way.
bool pair_uses(const TriangleSoup& soup, LargeArray<std::int64_t>& mate, LargeArray<std::uint8_t>& names_edge) {
  const LargeBuffer<EdgeUse> uses = sorted_edge_uses(soup);
  mate.assign(uses.size(), kNone);
  names_edge.assign(uses.size(), 0);
  std::atomic<bool> manifold{true};
  // Workers take whole edges: a chunk starts at its first use that begins an edge.
  const std::size_t chunks = std::max<std::size_t>(1, uses.size() / 8192);
  const auto edge_start = [&](std::size_t i) {
    while (i > 0 && i < uses.size() && uses[i].low == uses[i - 1].low && uses[i].high == uses[i - 1].high) ++i;
    return std::min(i, uses.size());
  };
  common::parallel_for(chunks, [&](std::size_t c, unsigned) {
    const std::size_t end = edge_start(uses.size() * (c + 1) / chunks);
    for (std::size_t i = edge_start(uses.size() * c / chunks); i < end;) {
      const std::size_t j = edge_uses_end(uses, i);
      const auto use = [&](std::size_t k) { return 3 * uses[k].triangle + uses[k].side; };
      names_edge[static_cast<std::size_t>(use(i))] = 1;  // the smallest triangle: added first
      if (j - i > 2 || (j - i == 2 && uses[i].forward == uses[i + 1].forward)) manifold = false;
      if (j - i == 2) {
        mate[static_cast<std::size_t>(use(i))] = use(i + 1);
        mate[static_cast<std::size_t>(use(i + 1))] = use(i);
      }
      i = j;
    }
  });
  return manifold;
}

// STEP 2: each vertex's last use (3 t + corner, of its last triangle) and triangle count.
void last_corners(const TriangleSoup& soup, LargeArray<std::int64_t>& last, LargeArray<std::int64_t>& count) {
  last.assign(soup.points_mm.size(), kNone);
  count.assign(soup.points_mm.size(), 0);
  for_corners_by_vertex(soup, [&](std::size_t t, int k, std::int64_t v) {
    last[static_cast<std::size_t>(v)] = static_cast<std::int64_t>(3 * t) + k;
    ++count[static_cast<std::size_t>(v)];
  });
}

// STEP 3: is every vertex one fan? Its triangles are walked round it from its last one, across the edge into
// the vertex (the mate leaves it), then the other way from the boundary if there is one.
bool single_fans(const LargeArray<std::int64_t>& mate, const LargeArray<std::int64_t>& last,
                 const LargeArray<std::int64_t>& count) {
  std::atomic<bool> ok{true};
  common::parallel_for(last.size(), [&](std::size_t v, unsigned) {
    if (last[v] == kNone) return;
    const std::int64_t start = last[v];  // a use leaving v: 3 t + corner
    std::int64_t seen = 1, u = start;
    bool closed = false;
    for (;;) {  // across the edge into v: use 3 t + (corner + 2) % 3; its mate is a use leaving v
      const std::int64_t into = u - u % 3 + (u % 3 + 2) % 3, next = mate[static_cast<std::size_t>(into)];
      if (next == kNone) break;
      if (next == start) {
        closed = true;
        break;
      }
      if (++seen > count[v]) break;
      u = next;
    }
    if (!closed)
      for (u = start;;) {  // across the edge leaving v: its mate enters v, so v is that use's next corner
        const std::int64_t back = mate[static_cast<std::size_t>(u)];
        if (back == kNone || ++seen > count[v]) break;
        u = back - back % 3 + (back % 3 + 1) % 3;
      }
    if (seen != count[v]) ok = false;
  });
  return ok;
}

}  // namespace

bool build_manifold_mesh(const TriangleSoup& soup, TriMesh& mesh) {
  const std::size_t n = soup.triangles.size(), uses = 3 * n;
  LargeArray<std::int64_t> mate, last, count;
  LargeArray<std::uint8_t> names_edge;
  if (!pair_uses(soup, mate, names_edge)) return false;
  last_corners(soup, last, count);
  if (!single_fans(mate, last, count)) return false;

  // STEP 4: edges numbered in the order of the uses that name them; half-edge 2 e runs as that use does.
  LargeArray<std::int64_t> halfedge(uses);
  std::int64_t edges = 0;
  for (std::size_t u = 0; u < uses; ++u)
    if (names_edge[u]) halfedge[u] = 2 * edges++;
  common::parallel_for(uses, [&](std::size_t u, unsigned) {
    if (!names_edge[u]) halfedge[u] = halfedge[static_cast<std::size_t>(mate[u])] + 1;
  });
  const auto corner = [&](std::size_t u, int step) {  // the vertex `step` corners on from use u's start
    return soup.triangles[u / 3][(u % 3 + step) % 3];
  };
  // The boundary half-edge leaving each boundary vertex: a use without a mate runs a -> b, its twin b -> a.
  LargeArray<std::int64_t> boundary_out(soup.points_mm.size(), kNone);
  common::parallel_for(uses, [&](std::size_t u, unsigned) {
    if (mate[u] == kNone) boundary_out[static_cast<std::size_t>(corner(u, 1))] = halfedge[u] ^ 1;
  });

  // STEP 5: the kernel's arrays, each element written by one index.
  mesh.resize(soup.points_mm.size(), static_cast<std::size_t>(edges), n);
  using VH = TriMesh::VertexHandle;
  using HH = TriMesh::HalfedgeHandle;
  common::parallel_for(soup.points_mm.size(), [&](std::size_t v, unsigned) {
    const Vec3& p = soup.points_mm[v];
    mesh.set_point(VH(static_cast<int>(v)), {p.x, p.y, p.z});
    if (last[v] == kNone) return;  // isolated: no half-edge
    const std::int64_t out = boundary_out[v] != kNone ? boundary_out[v] : halfedge[static_cast<std::size_t>(last[v])];
    mesh.set_halfedge_handle(VH(static_cast<int>(v)), HH(static_cast<int>(out)));
  });
  common::parallel_for(n, [&](std::size_t t, unsigned) {
    const TriMesh::FaceHandle face(static_cast<int>(t));
    for (std::size_t side = 0; side < 3; ++side) {
      const std::size_t u = 3 * t + side;
      const HH inner(static_cast<int>(halfedge[u]));
      mesh.set_vertex_handle(inner, VH(static_cast<int>(corner(u, 1))));
      mesh.set_face_handle(inner, face);
      mesh.set_next_halfedge_handle(inner, HH(static_cast<int>(halfedge[3 * t + (side + 1) % 3])));
      if (mate[u] != kNone) continue;
      const HH twin(static_cast<int>(halfedge[u] ^ 1));  // on the boundary: b -> a, then on from a
      mesh.set_vertex_handle(twin, VH(static_cast<int>(corner(u, 0))));
      mesh.set_boundary(twin);
      mesh.set_next_halfedge_handle(twin, HH(static_cast<int>(boundary_out[static_cast<std::size_t>(corner(u, 0))])));
    }
    mesh.set_halfedge_handle(face, HH(static_cast<int>(halfedge[3 * t + 2])));
  });
  return true;
}

}  // namespace engine
