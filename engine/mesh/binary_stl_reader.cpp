#include "engine/mesh/binary_stl_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "common/parallel_for.h"
#include "engine/core/large_array.h"

namespace engine {
namespace {

struct CornerBits {
  std::uint32_t x, y, z;
  bool operator==(const CornerBits&) const = default;
};

CornerBits corner_bits(const char* at) {
  CornerBits c;
  std::memcpy(&c.x, at, 4);
  std::memcpy(&c.y, at + 4, 4);
  std::memcpy(&c.z, at + 8, 4);
  if constexpr (std::endian::native == std::endian::big) {
    c.x = __builtin_bswap32(c.x), c.y = __builtin_bswap32(c.y), c.z = __builtin_bswap32(c.z);
  }
  // -0 and +0 are the same point (OpenMesh's reader compares values, not bits).
  constexpr std::uint32_t kNegativeZero = 0x80000000u;
  if (c.x == kNegativeZero) c.x = 0;
  if (c.y == kNegativeZero) c.y = 0;
  if (c.z == kNegativeZero) c.z = 0;
  return c;
}

std::uint64_t hash_of(const CornerBits& c) {
  std::uint64_t h = (static_cast<std::uint64_t>(c.x) << 32 | c.y) * 0x9E3779B97F4A7C15ull;
  h ^= (h >> 29) + static_cast<std::uint64_t>(c.z) * 0xC2B2AE3D27D4EB4Full;
  return h ^ (h >> 32);
}

double to_double(std::uint32_t bits) { return static_cast<double>(std::bit_cast<float>(bits)); }

// Open-addressing table from corner bits to the first corner with them (linear probing, grown at half load).
class CornerTable {
 public:
  explicit CornerTable(std::size_t expected) { resize(std::bit_ceil(std::max<std::size_t>(expected * 2, 64))); }

  // The first corner with the bits `c`, which is `next` when they are new.
  std::int32_t find_or_add(const CornerBits& c, std::int32_t next, std::uint64_t hash) {
    if (2 * (used_ + 1) > slots_.size()) grow();
    std::size_t i = hash & mask_;
    while (slots_[i].index >= 0) {
      if (slots_[i].bits == c) return slots_[i].index;
      i = (i + 1) & mask_;
    }
    slots_[i] = {c, next};
    ++used_;
    return next;
  }

 private:
  struct Slot {  // 16 bytes: four slots per cache line
    CornerBits bits{};
    std::int32_t index = -1;
  };
  void resize(std::size_t size) {
    slots_.assign(size, Slot{});
    mask_ = size - 1;
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    resize(old.size() * 2);
    for (const Slot& s : old) {
      if (s.index < 0) continue;
      std::size_t i = hash_of(s.bits) & mask_;
      while (slots_[i].index >= 0) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t used_ = 0;
};

}  // namespace

std::int64_t read_binary_stl(std::string_view bytes, const std::string& name, TriangleSoup& soup) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  if constexpr (std::endian::native == std::endian::big) count = __builtin_bswap32(count);
  if (3ull * count > 0x7FFFFFF0ull)
    throw common::InputError(name + ": binary STL of " + std::to_string(count) + " triangles: too many for the reader");
  const std::size_t corners = 3 * static_cast<std::size_t>(count);
  // STEP 1, on every core: each corner's bits and hash.
  LargeBuffer<CornerBits> bits(corners);
  LargeBuffer<std::uint64_t> hash(corners);
  common::parallel_for(count, [&](std::size_t t, unsigned) {
    for (std::size_t k = 0; k < 3; ++k) {
      bits[3 * t + k] = corner_bits(bytes.data() + 84 + 50 * t + 12 + 12 * k);
      hash[3 * t + k] = hash_of(bits[3 * t + k]);
    }
  });
  // STEP 2: the first corner with each corner's bits. The hashes are split into one shard a worker, each with
  // a table of its own that takes its corners in file order, so the first corner found does not depend on the
  // split. A closed surface has about half as many points as triangles; a table grows if it gets more.
  const std::size_t shards = common::worker_slots();
  LargeBuffer<std::int32_t> first(corners);  // every corner is in one shard
  common::parallel_for(
      shards,
      [&](std::size_t shard, unsigned) {
        CornerTable table(count / 2 / shards + 16);
        for (std::size_t c = 0; c < corners; ++c)
          if ((hash[c] >> 40) % shards == shard)
            first[c] = table.find_or_add(bits[c], static_cast<std::int32_t>(c), hash[c]);
      },
      1);
  // STEP 3: points numbered in order of first appearance; STEP 4: the triangles on their points, those with
  // two identical corners skipped. Both on every core, in order (parallel_compact).
  LargeBuffer<std::int64_t> point(corners);  // written at each point's first corner, the only one read
  common::parallel_compact(
      corners, [&](std::size_t c) { return first[c] == static_cast<std::int32_t>(c); },
      [&](std::size_t points) { soup.points_mm.assign(points, Vec3{}); },
      [&](std::size_t c, std::size_t slot) {
        point[c] = static_cast<std::int64_t>(slot);
        soup.points_mm[slot] = {to_double(bits[c].x), to_double(bits[c].y), to_double(bits[c].z)};
      });
  const auto corners_of = [&](std::size_t t) {
    std::array<std::int64_t, 3> corner{};
    for (std::size_t k = 0; k < 3; ++k) corner[k] = point[static_cast<std::size_t>(first[3 * t + k])];
    return corner;
  };
  const auto proper = [&](std::size_t t) {
    const std::array<std::int64_t, 3> c = corners_of(t);
    return c[0] != c[1] && c[1] != c[2] && c[0] != c[2];
  };
  common::parallel_compact(
      count, proper, [&](std::size_t kept) { soup.triangles.assign(kept, {}); },
      [&](std::size_t t, std::size_t slot) { soup.triangles[slot] = corners_of(t); });
  const auto skipped = static_cast<std::int64_t>(count - soup.triangles.size());
  return skipped;
}

}  // namespace engine
