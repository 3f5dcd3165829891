#pragma once
// LargeArray<T>: a std::vector whose large buffers (>= 4 MiB) are 2 MiB aligned and advised for transparent
// huge pages (madvise MADV_HUGEPAGE; this machine's THP setting is "madvise"). A million-triangle mesh fills
// arrays of hundreds of MB once each; with 4 KiB pages every first touch is a page fault, and in this VM the
// faults cost more than the work (perf: a third of the load time in exc_page_fault). Where the kernel has no
// huge page to give, the buffer behaves like any other. Small buffers use the ordinary allocator.
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace engine {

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
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p == nullptr) throw std::bad_alloc();
    ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kThreshold)
      ::operator delete(p);
    else
      std::free(p);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

template <class T>
using LargeArray = std::vector<T, HugePageAllocator<T>>;

}  // namespace engine
