#include "common/parallel_for.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "common/thread_limit.h"

namespace {

// Terms whose floating-point sum depends on the order of addition.
double term(std::size_t i) { return std::sin(static_cast<double>(i)) * std::pow(10.0, static_cast<double>(i % 17)); }

TEST(ParallelComputeOrderedApply, AppliesEveryResultOnceInIndexOrderOnAnyThreadCount) {
  constexpr std::size_t n = 100'003;  // not a multiple of the block
  double serial = 0;
  for (std::size_t i = 0; i < n; ++i) serial += term(i);
  for (const unsigned threads : {1u, 2u, 3u}) {
    const common::ThreadLimit limit(threads);
    std::atomic<std::size_t> computed{0};
    std::size_t next = 0;
    bool in_order = true;
    double sum = 0;
    common::parallel_compute_ordered_apply<double>(
        n,
        [&](std::size_t i) {
          ++computed;
          return term(i);
        },
        [&](std::size_t i, const double& value) {
          in_order = in_order && i == next;
          ++next;
          sum += value;
        },
        1000);
    EXPECT_EQ(computed.load(), n) << threads << " threads";
    EXPECT_EQ(next, n) << threads << " threads";
    EXPECT_TRUE(in_order) << threads << " threads";
    EXPECT_EQ(sum, serial) << threads << " threads: the sum must be the serial loop's, bit for bit";
  }
}

TEST(ParallelComputeOrderedApply, OneApplyAtATimeWhileLaterChunksAreComputed) {
  constexpr std::size_t n = 20'000;
  const common::ThreadLimit limit(3);
  std::atomic<int> applying{0};
  int most_at_once = 0;
  std::vector<std::size_t> order;
  common::parallel_compute_ordered_apply<std::size_t>(
      n, [](std::size_t i) { return 3 * i; },
      [&](std::size_t i, const std::size_t& value) {
        most_at_once = std::max(most_at_once, ++applying);
        EXPECT_EQ(value, 3 * i);
        order.push_back(i);
        --applying;
      },
      1);
  EXPECT_EQ(most_at_once, 1);
  ASSERT_EQ(order.size(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(order[i], i);
}

TEST(ParallelComputeOrderedApply, AnExceptionInComputeReachesTheCaller) {
  const common::ThreadLimit limit(2);
  EXPECT_THROW(common::parallel_compute_ordered_apply<int>(
                   10'000,
                   [](std::size_t i) -> int {
                     if (i == 7'777) throw std::runtime_error("bad index");
                     return 0;
                   },
                   [](std::size_t, const int&) {}, 100),
               std::runtime_error);
}

TEST(ParallelComputeOrderedApply, NothingToDoCallsNothing) {
  bool called = false;
  common::parallel_compute_ordered_apply<int>(
      0,
      [&](std::size_t) {
        called = true;
        return 0;
      },
      [&](std::size_t, const int&) { called = true; });
  EXPECT_FALSE(called);
}

}  // namespace
