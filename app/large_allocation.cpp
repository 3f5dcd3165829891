// The program's global operator new: blocks of 4 MiB and more are 2 MiB aligned and advised for transparent
// huge pages (madvise MADV_HUGEPAGE), everything else goes to malloc as before.
//
// Why: a million-triangle job builds OpenMesh meshes, copies and lists of hundreds of MB, each touched once
// soon after it is allocated. With 4 KiB pages every first touch is a page fault, and on a virtual machine a
// fault costs microseconds: 1M refine took 112,000 faults and 1.2-1.8 s of system time out of 4-5 s. With
// huge pages it takes 9,000 faults and 0.6 s. engine's LargeArray does the same for the engine's own arrays,
// but OpenMesh's property vectors use std::allocator, so only operator new reaches them.
//
// Every block comes from malloc or aligned_alloc, so operator delete stays std::free whatever its form
// (sized or not, from whichever library). Where THP is off or no huge page is free the advice does nothing.
// Not built under AddressSanitizer, whose own operator new must stay in place to check new/delete pairs.
#if !defined(__SANITIZE_ADDRESS__)
#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kThreshold = std::size_t{4} << 20;  // rounding wastes at most a third of a block

void* allocate(std::size_t bytes) {
  if (bytes < kThreshold) return std::malloc(bytes == 0 ? 1 : bytes);
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* block = std::aligned_alloc(kHugePage, rounded);
  if (block != nullptr) ::madvise(block, rounded, MADV_HUGEPAGE);  // advice only
  return block;
}

void* allocate_or_throw(std::size_t bytes) {
  for (;;) {
    if (void* block = allocate(bytes)) return block;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t bytes) { return allocate_or_throw(bytes); }
void* operator new[](std::size_t bytes) { return allocate_or_throw(bytes); }
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept { return allocate(bytes); }
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept { return allocate(bytes); }
void operator delete(void* block) noexcept { std::free(block); }
void operator delete[](void* block) noexcept { std::free(block); }
void operator delete(void* block, std::size_t) noexcept { std::free(block); }
void operator delete[](void* block, std::size_t) noexcept { std::free(block); }
void operator delete(void* block, const std::nothrow_t&) noexcept { std::free(block); }
void operator delete[](void* block, const std::nothrow_t&) noexcept { std::free(block); }
#endif
