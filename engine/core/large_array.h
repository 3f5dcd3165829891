#pragma once
// LargeArray<T>: a std::vector whose large buffers (>= 4 MiB) are 2 MiB aligned and advised for transparent
// huge pages (madvise MADV_HUGEPAGE; this machine's THP setting is "madvise"). A million-triangle mesh fills
// arrays of hundreds of MB once each; with 4 KiB pages every first touch is a page fault, and on a virtual machine the
// faults cost more than the work (perf: a third of the load time in exc_page_fault). Where the kernel has no
// huge page to give, the buffer behaves like any other. Small buffers use the ordinary allocator.
// Freed large buffers are kept (up to 512 MiB in all, until release_cached_large_buffers) and handed out again for a
// request of about their size: the stages of a load allocate and free arrays of similar sizes one after another, and a
// reused buffer needs neither faults nor the kernel's zeroing of fresh pages.
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace engine {

/// A buffer of `bytes` (a multiple of 2 MiB), 2 MiB aligned and huge-page advised, reused if one is cached.
void* allocate_large_buffer(std::size_t bytes);
/// Returns a buffer from allocate_large_buffer (cached for reuse, or freed when the cache is full).
void free_large_buffer(void* buffer, std::size_t bytes) noexcept;
/// Frees every cached buffer (the end of a stage: the memory goes back, the peak stays that of the stage).
void release_cached_large_buffers() noexcept;

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  static constexpr std::size_t kThreshold = std::size_t{4} << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  /// n elements; huge-page advised when n * sizeof(T) >= 4 MiB. Throws std::bad_alloc.
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) return static_cast<T*>(::operator new(bytes));
    return static_cast<T*>(allocate_large_buffer((bytes + kHugePage - 1) / kHugePage * kHugePage));
  }
  void deallocate(T* p, std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold)
      ::operator delete(p);
    else
      free_large_buffer(p, (bytes + kHugePage - 1) / kHugePage * kHugePage);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

template <class T>
using LargeArray = std::vector<T, HugePageAllocator<T>>;

/// HugePageAllocator that leaves the elements unwritten when a vector grows (`LargeBuffer<T> a(n)`, `resize`),
/// for an array that a parallel loop fills: its pages are then first touched (faulted in, zeroed by the kernel)
/// on every core, where value-initialisation would write all of them on the calling thread first (a million
/// drop-cutter triangles are 300 MB). T must be trivially copyable and destructible (an implicit-lifetime type:
/// its objects exist once the storage does); every element must be written before it is read.
template <class T>
struct UnwrittenHugePageAllocator : HugePageAllocator<T> {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = UnwrittenHugePageAllocator<U>;
  };

  UnwrittenHugePageAllocator() = default;
  template <class U>
  UnwrittenHugePageAllocator(const UnwrittenHugePageAllocator<U>&) {}

  template <class U>
  void construct(U*) noexcept {
    static_assert(std::is_trivially_copyable_v<U> && std::is_trivially_destructible_v<U>,
                  "an unwritten element must be an implicit-lifetime type");
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
using LargeBuffer = std::vector<T, UnwrittenHugePageAllocator<T>>;

}  // namespace engine
