#include "dnc/flow/pacer.h"

#include <gtest/gtest.h>

namespace dnc {
namespace {

using Clock = std::chrono::steady_clock;

TEST(Pacer, NeverMoreThanMaxInFlight) {
  Pacer pacer({1000.0, 24, 8});
  const auto t0 = Clock::now();
  std::size_t total = 0;
  for (int i = 0; i < 10; ++i) {
    const std::size_t n = pacer.allowance(t0);
    pacer.on_written(n, t0);
    total += n;
  }
  EXPECT_EQ(total, 24u);  // all at one instant: the in-flight limit, in chunks of 8
  EXPECT_EQ(pacer.allowance(t0), 0u);
  EXPECT_NEAR(pacer.modelled_in_flight(t0), 24.0, 1e-6);
}

TEST(Pacer, SustainsTheLineRate) {
  Pacer pacer({1000.0, 24, 8});
  auto now = Clock::now();
  const auto t0 = now;
  std::size_t written = 0;
  while (written < 10000) {
    const std::size_t n = pacer.allowance(now);
    if (n == 0) {
      now = pacer.next_fit(8, now);
      continue;
    }
    pacer.on_written(n, now);
    written += n;
  }
  const double seconds = std::chrono::duration<double>(pacer.drained_at() - t0).count();
  EXPECT_NEAR(written / seconds, 1000.0, 5.0);
}

TEST(Pacer, DriverQueueCountsAsInFlight) {
  Pacer pacer({1000.0, 24, 8});
  EXPECT_EQ(pacer.allowance(Clock::now(), 20), 4u);
  EXPECT_EQ(pacer.allowance(Clock::now(), 30), 0u);
}

TEST(Pacer, NoCreditBuildsUpWhileIdle) {
  Pacer pacer({1000.0, 24, 8});
  const auto t0 = Clock::now();
  pacer.on_written(8, t0);
  const auto later = t0 + std::chrono::seconds(10);  // held for 10 s: still at most 24 in flight
  std::size_t burst = 0;
  for (std::size_t n = pacer.allowance(later); n > 0; n = pacer.allowance(later)) {
    pacer.on_written(n, later);
    burst += n;
  }
  EXPECT_EQ(burst, 24u);
}

}  // namespace
}  // namespace dnc
