// The conversion layer (io/convert.hpp): numbers to kernel geometry and back
// through a kernel value, the same for every kernel.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "clipkit/io/convert.hpp"

namespace ck = clipkit;
namespace io = clipkit::io;
using ck::Rational;

namespace {

Rational q(long n, long d = 1) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

std::string error_of(auto f) {
  try {
    f();
  } catch (const ck::InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(IoConvert, TheFixedKernelValueCarriesItsGrid) {
  const ck::FixedKernel f8;  // the default grid
  EXPECT_EQ(f8.grid_bits(), ck::FixedKernel::kDefaultFracBits);
  const ck::FixedKernel f2(2);
  EXPECT_EQ(f2.grid_bits(), 2);
  EXPECT_EQ(ck::FixedKernel::with_grid(5).grid_bits(), 5);
  EXPECT_EQ(ck::FloatKernel::with_grid(5).grid_bits(), 0);
  EXPECT_EQ(f2.read(q(3, 4)), 3);  // 3/4 = 3 units of 1/4
  EXPECT_EQ(f2.read(q(1, 8)), 0);  // 1/2 unit: ties to even
  EXPECT_EQ(f2.read(q(3, 8)), 2);  // 3/2 units: ties to even
  EXPECT_EQ(f2.value(3), q(3, 4));
  EXPECT_EQ(f2.approx(3), 0.75);
  EXPECT_EQ(f8.value(f8.read(0.5)), q(1, 2));
  EXPECT_EQ(error_of([] { ck::FixedKernel bad(25); }), "frac-bits 25 outside [0, 24]");
  EXPECT_EQ(error_of([&] { (void)f2.read(q(1, 8), "p", true); }),
            "p: coordinate 1/8 is not a multiple of 2^-2");
  EXPECT_NE(error_of([&] {
              (void)f2.read(Rational(mpz_class(1) << 40), "p");
            }).find("exceeds the fixed kernel limit (2^31 - 1) * 2^-2"),
            std::string::npos);
}

TEST(IoConvert, RingsRoundTripThroughEveryKernel) {
  const std::vector<std::vector<ck::Point2<Rational>>> rings = {
      {{q(0), q(0)}, {q(4), q(0)}, {q(4), q(3)}}, {{q(1, 4), q(1, 2)}, {q(-3, 2), q(5)}}};
  auto round_trip = [&](const auto& k) {
    const auto kr = io::to_kernel(k, rings);
    EXPECT_EQ(kr.size(), rings.size());
    return io::exact(k, kr);
  };
  // Every value above is a multiple of 2^-2 and a double: unchanged.
  EXPECT_EQ(round_trip(ck::FloatKernel{}), rings);
  EXPECT_EQ(round_trip(ck::FixedKernel(2)), rings);
  EXPECT_EQ(round_trip(ck::ExactKernel{}), rings);
  // At F = 0 the fixed kernel rounds 1/4 to 0, 1/2 to 0 (even), -3/2 to -2.
  const auto r0 = round_trip(ck::FixedKernel(0));
  EXPECT_EQ(r0[1][0].x, q(0));
  EXPECT_EQ(r0[1][0].y, q(0));
  EXPECT_EQ(r0[1][1].x, q(-2));
  // A polygon with a hole, a multipolygon and a box, the same way.
  const ck::Polygon<Rational> p({{q(0), q(0)}, {q(8), q(0)}, {q(8), q(8)}},
                                {{{q(1), q(1)}, {q(2), q(1)}, {q(2), q(2)}}});
  const ck::FixedKernel f3(3);
  const auto kp = io::to_kernel(f3, p);
  EXPECT_EQ(kp.outer()[1].x, 64);
  EXPECT_EQ(kp.holes()[0][2].y, 16);
  const ck::MultiPolygon<Rational> mp = {p};
  EXPECT_EQ(io::exact(f3, io::to_kernel(f3, mp)), mp);
  const auto box = io::to_kernel(f3, ck::Box2<Rational>{q(-1), q(-1, 8), q(1), q(2)});
  EXPECT_EQ(box.xmin, -8);
  EXPECT_EQ(box.ymin, -1);
  EXPECT_EQ(box.ymax, 16);
  EXPECT_EQ(io::approx(f3, kp.outer())[2].y, 8.0);
}

TEST(IoConvert, ErrorsNameWhereAndTheValue) {
  const std::vector<ck::Point2<double>> r = {{0, 0}, {1e300, 0}};
  EXPECT_NE(error_of([&] {
              (void)io::to_kernel(ck::FloatKernel{}, r, "ring 1");
            }).find("ring 1: coordinate 1e+300 exceeds the float kernel limit 2^200"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              (void)io::to_kernel(ck::FixedKernel{}, r, "ring 1");
            }).find("ring 1: coordinate"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { (void)io::to_kernel(ck::ExactKernel{}, r, "ring 1"); }), "no error");
}

TEST(IoConvert, TextAndFlagsOfEachKernel) {
  EXPECT_EQ(io::format(ck::FloatKernel{}, 0.1), "0.1");
  EXPECT_EQ(io::format(ck::FixedKernel(2), 3), "3/4");
  EXPECT_EQ(io::format(ck::FixedKernel(2), 3, io::NumberStyle::decimal), "0.75");
  EXPECT_EQ(io::format(ck::ExactKernel{}, q(-1, 3)), "-1/3");
  EXPECT_EQ(io::format_param(ck::FloatKernel{}, 0.5), "0.5");
  EXPECT_EQ(io::format_param(ck::ExactKernel{}, q(1, 3)), "1/3");
  // A derived number (an area) is written as the kernel writes coordinates.
  EXPECT_EQ(io::format_derived(ck::FloatKernel{}, q(1, 3)), "0.3333333333333333");
  EXPECT_EQ(io::format_derived(ck::FixedKernel{}, q(1, 3)), "1/3");
  EXPECT_EQ(io::grid_unit(ck::FixedKernel(3)), q(1, 8));
  EXPECT_EQ(io::grid_unit(ck::FloatKernel{}), q(1));
  EXPECT_EQ(io::kernel_flags(ck::FloatKernel{}), "--kernel float");
  EXPECT_EQ(io::kernel_flags(ck::FixedKernel(12)), "--kernel fixed --frac-bits 12");
  EXPECT_EQ(io::kernel_flags(ck::ExactKernel{}), "--kernel exact");
}

TEST(IoConvert, OpenAndClosedRings) {
  using P = ck::Point2<int>;
  const io::ClosedRing<int> closed = {P{0, 0}, P{1, 0}, P{1, 1}, P{0, 0}};
  const ck::Ring<int> open = io::open_ring(closed);
  EXPECT_EQ(open.size(), 3u);
  EXPECT_EQ(io::closed_ring(open), closed);
  EXPECT_EQ(io::open_ring(io::ClosedRing<int>{P{0, 0}, P{1, 0}}).size(), 2u);  // not closed
  EXPECT_TRUE(io::closed_ring(ck::Ring<int>{}).empty());
}
