// GMP's memory functions (issue 17, item 2): a failed system allocation is
// served from the emergency reserve, flagged, and reported by check() as
// std::bad_alloc; GMP itself always returns normally.
#include <gtest/gtest.h>

#include <gmpxx.h>

#include <cstdlib>
#include <cstring>
#include <new>

#include "clipkit/core/gmp_memory.hpp"
#include "clipkit/core/rational.hpp"

namespace gm = clipkit::gmp_memory;

TEST(GmpMemory, InstalledAtStartupOverGmpsDefaults) {
  EXPECT_TRUE(gm::installed());
  EXPECT_TRUE(gm::install());  // idempotent
  EXPECT_FALSE(gm::failed());
  EXPECT_EQ(gm::reserve_available(), gm::kReserveBytes);
}

TEST(GmpMemory, AFailedAllocationIsServedFromTheReserveAndReported) {
  gm::detail::fail_next_system_allocations(1);
  void* p = gm::allocate(1000);
  ASSERT_NE(p, nullptr);
  std::memset(p, 0xAB, 1000);  // usable memory
  EXPECT_TRUE(gm::failed());
  EXPECT_LT(gm::reserve_available(), gm::kReserveBytes);
  // realloc of a reserve block moves it to the system, contents kept
  void* q = gm::reallocate(p, 1000, 5000);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(static_cast<unsigned char*>(q)[999], 0xAB);
  gm::release(q, 5000);
  EXPECT_EQ(gm::reserve_available(), gm::kReserveBytes);  // whole again
  EXPECT_THROW(gm::check(), std::bad_alloc);
  EXPECT_FALSE(gm::failed());
  EXPECT_NO_THROW(gm::check());
}

TEST(GmpMemory, AFailedReallocationKeepsTheContents) {
  void* p = gm::allocate(64);
  std::memset(p, 7, 64);
  gm::detail::fail_next_system_allocations(1);
  void* q = gm::reallocate(p, 64, 100000);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(static_cast<unsigned char*>(q)[63], 7);
  EXPECT_TRUE(gm::failed());
  gm::release(q, 100000);
  EXPECT_THROW(gm::check(), std::bad_alloc);
}

TEST(GmpMemory, GmpArithmeticReturnsNormallyAndTheNextSafePointThrows) {
  // Every system allocation fails for a while: GMP computes from the reserve
  // (its result is right), and the next clipkit safe point throws.
  mpz_class a;
  mpz_ui_pow_ui(a.get_mpz_t(), 3, 5000);
  gm::detail::fail_next_system_allocations(1000);
  mpz_class b = a * a + 1;
  gm::detail::fail_next_system_allocations(0);
  EXPECT_TRUE(gm::failed());
  mpz_class c;
  mpz_ui_pow_ui(c.get_mpz_t(), 3, 10000);
  EXPECT_EQ(b, c + 1);
  EXPECT_THROW(gm::check(), std::bad_alloc);
  // a reserve block that is still alive when the reserve is re-armed stays
  // valid; a fresh reserve is armed meanwhile
  EXPECT_EQ(gm::reserve_available(), gm::kReserveBytes);
  b = 0;
  EXPECT_EQ(gm::reserve_available(), gm::kReserveBytes);
}

TEST(GmpMemory, ParsingIsASafePoint) {
  gm::detail::fail_next_system_allocations(1000);
  EXPECT_THROW(clipkit::parse_rational("1e1000"), std::bad_alloc);
  gm::detail::fail_next_system_allocations(0);
  EXPECT_FALSE(gm::failed());
  EXPECT_EQ(clipkit::parse_rational("1e3"), clipkit::Rational(1000));
}

TEST(GmpMemory, TheLastResortRunsWhenTheReserveCannotHoldARequest) {
  EXPECT_EXIT(
      {
        gm::set_last_resort([](std::size_t) noexcept { std::_Exit(3); });
        gm::detail::fail_next_system_allocations(2);
        (void)gm::allocate(gm::kReserveBytes + 1);  // neither the system nor the reserve
      },
      ::testing::ExitedWithCode(3), "");
}
