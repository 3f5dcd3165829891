#include "engine/core/large_array.h"

#include <sys/mman.h>

#include <cstdlib>
#include <map>
#include <mutex>

namespace engine {
namespace {

constexpr std::size_t kCacheLimitBytes = std::size_t{512} << 20;

// Freed buffers by size; a request takes the smallest one at least its size and at most 1.5 times it.
struct BufferCache {
  std::mutex mutex;
  std::multimap<std::size_t, void*> free_buffers;
  std::size_t cached_bytes = 0;
};

BufferCache& cache() {
  static BufferCache* instance = new BufferCache;  // never destroyed: buffers may be freed during exit
  return *instance;
}

}  // namespace

void* allocate_large_buffer(std::size_t bytes) {
  BufferCache& c = cache();
  {
    const std::lock_guard<std::mutex> lock(c.mutex);
    const auto it = c.free_buffers.lower_bound(bytes);
    if (it != c.free_buffers.end() && it->first <= bytes + bytes / 2) {
      // A larger buffer serves a smaller request; when freed it is recorded at the smaller size, which
      // it still holds (std::free needs no size).
      void* buffer = it->second;
      c.cached_bytes -= it->first;
      c.free_buffers.erase(it);
      return buffer;
    }
  }
  void* buffer = std::aligned_alloc(HugePageAllocator<char>::kHugePage, bytes);
  if (buffer == nullptr) throw std::bad_alloc();
  ::madvise(buffer, bytes, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
  return buffer;
}

void free_large_buffer(void* buffer, std::size_t bytes) noexcept {
  BufferCache& c = cache();
  {
    const std::lock_guard<std::mutex> lock(c.mutex);
    if (c.cached_bytes + bytes <= kCacheLimitBytes) {
      c.free_buffers.emplace(bytes, buffer);
      c.cached_bytes += bytes;
      return;
    }
  }
  std::free(buffer);
}

}  // namespace engine

namespace engine {

void release_cached_large_buffers() noexcept {
  BufferCache& c = cache();
  const std::lock_guard<std::mutex> lock(c.mutex);
  for (const auto& [bytes, buffer] : c.free_buffers) std::free(buffer);
  c.free_buffers.clear();
  c.cached_bytes = 0;
}

}  // namespace engine
