// app/large_allocation.cpp (linked into this suite as into the program): large blocks from operator new are
// 2 MiB aligned and advised for huge pages, small ones are not, and every form of delete takes them back.
#include <gtest/gtest.h>
#include <sys/mman.h>

#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

// The VmFlags of the mapping of /proc/self/smaps that holds `address` ("" when none does).
std::string vm_flags_of(const void* address) {
  const auto target = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> begin >> dash >> end && dash == '-' && line.find(':') > line.find(' ')) {
      inside = begin <= target && target < end;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line.substr(8) + " ";
  }
  return "";
}

bool huge_page_advised(const void* address) { return vm_flags_of(address).find(" hg ") != std::string::npos; }

// A kernel without transparent huge pages refuses the advice; the replacement then gives ordinary pages.
bool kernel_takes_huge_page_advice() {
  const std::size_t bytes = std::size_t{4} << 20;
  void* region = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (region == MAP_FAILED) return false;
  const bool taken = ::madvise(region, bytes, MADV_HUGEPAGE) == 0;
  ::munmap(region, bytes);
  return taken;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kReplaced = false;  // AddressSanitizer keeps its own operator new
#else
constexpr bool kReplaced = true;
#endif

TEST(LargeAllocation, LargeBlocksAreAlignedToAHugePageAndAdvised) {
  if (!kReplaced) GTEST_SKIP() << "operator new is AddressSanitizer's in this build";
  if (!kernel_takes_huge_page_advice()) GTEST_SKIP() << "this kernel has no transparent huge pages";
  const std::unique_ptr<char[]> block(new char[std::size_t{8} << 20]);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(block.get()) % (std::size_t{2} << 20), 0u);
  EXPECT_TRUE(huge_page_advised(block.get())) << vm_flags_of(block.get());
  block[0] = 1;
  block[(std::size_t{8} << 20) - 1] = 2;  // the whole requested size is usable
  EXPECT_EQ(block[0] + block[(std::size_t{8} << 20) - 1], 3);
}

TEST(LargeAllocation, VectorsGrownPastTheThresholdAreAdvisedAndSmallOnesAreNot) {
  if (!kReplaced) GTEST_SKIP() << "operator new is AddressSanitizer's in this build";
  if (!kernel_takes_huge_page_advice()) GTEST_SKIP() << "this kernel has no transparent huge pages";
  std::vector<double> large;
  for (int i = 0; i < 1'000'000; ++i) large.push_back(i);  // 8 MB: reallocated through sized delete
  EXPECT_TRUE(huge_page_advised(large.data())) << vm_flags_of(large.data());
  EXPECT_DOUBLE_EQ(large[999'999], 999'999.0);
  const std::vector<double> small(1000, 1.0);
  EXPECT_FALSE(huge_page_advised(small.data())) << vm_flags_of(small.data());
}

TEST(LargeAllocation, NothrowAndArrayFormsRoundTrip) {
  for (const std::size_t bytes : {std::size_t{0}, std::size_t{1}, std::size_t{4} << 20, std::size_t{5} << 20}) {
    char* a = new (std::nothrow) char[bytes];
    ASSERT_NE(a, nullptr) << bytes;
    delete[] a;
    void* b = ::operator new(bytes, std::nothrow);
    ASSERT_NE(b, nullptr) << bytes;
    ::operator delete(b, std::nothrow);
    void* c = ::operator new(bytes);
    ::operator delete(c, bytes);
  }
}

}  // namespace
