// The lazy exact kernel's number (core/lazy.hpp): enclosures, exact values on
// demand, no GMP for what the filters settle, no recursion, shared forcing.
#include <gmp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "clipkit/core/lazy.hpp"

namespace ck = clipkit;
using ck::Lazy;
using ck::LazyKernel;
using ck::Rational;

namespace {

// Counts GMP allocations while alive (over whatever functions are installed).
class GmpAllocations {
 public:
  GmpAllocations() {
    mp_get_memory_functions(&alloc_, &realloc_, &free_);
    count_ = 0;
    mp_set_memory_functions(&counted_alloc, &counted_realloc, free_);
  }
  ~GmpAllocations() { mp_set_memory_functions(alloc_, realloc_, free_); }
  long count() const { return count_; }

 private:
  static void* counted_alloc(std::size_t n) {
    ++count_;
    return alloc_(n);
  }
  static void* counted_realloc(void* p, std::size_t old, std::size_t n) {
    ++count_;
    return realloc_(p, old, n);
  }
  static inline void* (*alloc_)(std::size_t) = nullptr;
  static inline void* (*realloc_)(void*, std::size_t, std::size_t) = nullptr;
  static inline void (*free_)(void*, std::size_t) = nullptr;
  static inline long count_ = 0;
};

Rational q(long n, long d = 1) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

bool encloses(const Lazy& v) {
  const auto iv = v.interval();
  const Rational e = v.exact();
  return (std::isinf(iv.lo) || ck::rational_from_double(iv.lo) <= e) &&
         (std::isinf(iv.hi) || e <= ck::rational_from_double(iv.hi));
}

}  // namespace

TEST(Lazy, DoublesAndRationalsKeepTheirExactValue) {
  EXPECT_TRUE(Lazy(0.1).is_double());
  EXPECT_EQ(Lazy(0.1).exact(), ck::rational_from_double(0.1));
  EXPECT_TRUE(Lazy(q(3, 8)).is_double());  // a double: no node
  EXPECT_TRUE(Lazy(Rational(mpz_class(1) << 70)).is_double());
  const Lazy third(q(1, 3));
  EXPECT_FALSE(third.is_double());
  EXPECT_EQ(third.exact(), q(1, 3));
  EXPECT_TRUE(encloses(third));
  EXPECT_EQ(LazyKernel::compare(third, Lazy(q(1, 3))), 0);
  EXPECT_EQ(LazyKernel::compare(third, Lazy(1.0 / 3.0)), 1);  // 1/3 > the nearest double
  EXPECT_EQ(LazyKernel::sign(LazyKernel::neg(third)), -1);
  // Overlapping intervals decided exactly give -1, 0 or 1, like every
  // kernel's compare (found by fuzz_line_clip: GMP's cmp returned -2 and the
  // convex window's winding count disagreed with the exact kernel's).
  const Lazy below_two(Rational(mpz_class(1) << 67) / Rational(mpz_class(1) << 66) -
                       Rational(1, mpz_class(1) << 66));  // 2 - 2^-66: not a double
  EXPECT_FALSE(below_two.is_double());
  EXPECT_EQ(LazyKernel::compare(below_two, Lazy(2.0)), -1);
  EXPECT_EQ(LazyKernel::compare(Lazy(2.0), below_two), 1);
  EXPECT_EQ(LazyKernel::compare(below_two, below_two), 0);
}

TEST(Lazy, ConstructionsEncloseTheirExactValueAndEqualTheExactKernels) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int i = 0; i < 2000; ++i) {
    // A segment and a vertical line x = c between its ends; sometimes a
    // rational operand (a leaf) so the interval is not a point.
    const double px = u(rng), py = u(rng), qx = px + 1 + std::fabs(u(rng)), qy = u(rng);
    const Rational c = i % 3 == 0
                           ? (ck::rational_from_double(px) * 2 + ck::rational_from_double(qx)) / 3
                           : ck::rational_from_double(px + (qx - px) / 2);
    const LazyKernel::Point p{Lazy(px), Lazy(py)}, qq{Lazy(qx), Lazy(qy)};
    const Lazy x(c);
    const Lazy y = LazyKernel::y_at_x(p, qq, x);
    const Lazy t = LazyKernel::param_x(p, qq, x);
    EXPECT_TRUE(encloses(y)) << i;
    EXPECT_TRUE(encloses(t)) << i;
    const ck::Point2<Rational> ep{p.x.exact(), p.y.exact()}, eq{qq.x.exact(), qq.y.exact()};
    EXPECT_EQ(y.exact(), ck::ExactKernel::y_at_x(ep, eq, c));
    EXPECT_EQ(t.exact(), ck::ExactKernel::param_x(ep, eq, c));
    // A node of nodes: still enclosed, still the exact kernel's value.
    const Lazy z = LazyKernel::x_at_y(p, qq, LazyKernel::y_at_x(p, qq, x));
    EXPECT_TRUE(encloses(z));
    EXPECT_EQ(z.exact(), c);  // back on the same line
  }
}

TEST(Lazy, ClippingDoublesThatTheFiltersSettleAllocatesNoGmp) {
  const ck::Box2<Lazy> w{Lazy(-1), Lazy(-1), Lazy(1), Lazy(1)};
  std::vector<ck::Segment2<Lazy>> segs = {
      {{Lazy(-3.0), Lazy(0.25)}, {Lazy(3.0), Lazy(-0.5)}},  // clipped on both sides
      {{Lazy(0.1), Lazy(0.2)}, {Lazy(0.3), Lazy(0.4)}},     // accepted
      {{Lazy(2.0), Lazy(2.0)}, {Lazy(3.0), Lazy(5.0)}},     // rejected
      {{Lazy(0.0), Lazy(-2.0)}, {Lazy(0.5), Lazy(0.75)}},   // clipped once
  };
  std::vector<ck::LineClipResult<LazyKernel>> out;
  {
    const GmpAllocations gmp;
    for (const auto& s : segs) {
      out.push_back(ck::liang_barsky<LazyKernel>(s, w));
      out.push_back(ck::cohen_sutherland<LazyKernel>(s, w));
    }
    double sum = 0;
    for (const auto& r : out) sum += r.segment.a.x.approx() + r.t1.approx();
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_EQ(gmp.count(), 0);
  }
  EXPECT_EQ(out[0].status, ck::ClipStatus::clipped);
  EXPECT_EQ(out[2].status, ck::ClipStatus::accepted);
  EXPECT_EQ(out[4].status, ck::ClipStatus::rejected);
  EXPECT_FALSE(out[0].segment.a.y.exact_known());
  // Asking for the exact value computes it (and GMP is used then).
  const GmpAllocations gmp;
  EXPECT_EQ(out[0].segment.a.y.exact(),  // y at x = -1 on the first segment
            ck::ExactKernel::y_at_x({q(-3), q(1, 4)}, {q(3), q(-1, 2)}, q(-1)));
  EXPECT_EQ(out[0].t0.exact(), q(1, 3));
  EXPECT_GT(gmp.count(), 0);
  EXPECT_TRUE(out[0].segment.a.y.exact_known());
}

TEST(Lazy, DeepChainsAreForcedAndReleasedWithoutRecursion) {
  // 200,000 nested negations of 1/3: a recursive evaluation or release
  // would overflow the stack.
  Lazy v(q(1, 3));
  for (int i = 0; i < 200000; ++i) v = LazyKernel::neg(v);
  EXPECT_EQ(v.exact(), q(1, 3));  // an even count
  EXPECT_EQ(LazyKernel::compare(v, Lazy(q(1, 3))), 0);
  v = Lazy();  // releases the chain
  EXPECT_TRUE(v.is_double());
}

TEST(Lazy, ConcurrentForcingGivesOneValue) {
  const LazyKernel::Point p{Lazy(q(1, 3)), Lazy(0.5)}, qq{Lazy(2.0), Lazy(q(7, 3))};
  for (int round = 0; round < 50; ++round) {
    const Lazy y = LazyKernel::y_at_x(p, qq, Lazy(1.0));
    std::vector<Rational> got(4);
    std::vector<std::thread> ts;
    for (int i = 0; i < 4; ++i) ts.emplace_back([&, i] { got[i] = y.exact(); });
    for (auto& t : ts) t.join();
    for (const auto& g : got) EXPECT_EQ(g, got[0]);
    EXPECT_TRUE(encloses(y));
  }
}

// The last reference of a node may be dropped without a locked decrement
// (a count of 1 is the dropper's own): shared nodes with node operands,
// dropped by four threads at once, each forcing its copy first. Every value
// is right, and each node is freed once (the ASan build of this test would
// report a double free or a use after free).
TEST(Lazy, ReferencesDroppedConcurrentlyFreeEachNodeOnce) {
  const Rational expect = ck::ExactKernel::y_at_x({q(-1, 3), q(1, 2)}, {q(2), q(1, 3)}, q(1));
  for (int round = 0; round < 200; ++round) {
    std::vector<Lazy> copies;
    {
      const Lazy base = LazyKernel::neg(Lazy(q(1, 3)));  // a node
      const LazyKernel::Point p{base, Lazy(0.5)}, qq{Lazy(2.0), LazyKernel::neg(base)};
      const Lazy y = LazyKernel::y_at_x(p, qq, Lazy(1.0));  // a node with node operands
      EXPECT_FALSE(y.is_double());
      copies.assign(4, y);
    }  // from here only the copies hold the DAG
    std::vector<Rational> got(4);
    std::vector<std::thread> ts;
    for (int i = 0; i < 4; ++i)
      ts.emplace_back([&, i] {
        got[static_cast<std::size_t>(i)] = copies[static_cast<std::size_t>(i)].exact();
        copies[static_cast<std::size_t>(i)] = Lazy();
      });
    for (auto& t : ts) t.join();
    for (const auto& g : got) EXPECT_EQ(g, expect);
  }
}

TEST(Lazy, KernelValidationAndConversions) {
  EXPECT_THROW(LazyKernel::from_double(std::nan(""), 0, "p"), ck::InvalidInput);
  EXPECT_THROW(LazyKernel{}.read(INFINITY, "p"), ck::InvalidInput);
  EXPECT_TRUE(LazyKernel::valid(Lazy(1e300)));
  EXPECT_EQ(LazyKernel::to_double(Lazy(q(1, 3)), 0), 1.0 / 3.0);
  EXPECT_EQ(LazyKernel::as_float(Lazy(0.5)), 0.5);
  EXPECT_FALSE(LazyKernel::as_float(Lazy(q(1, 3))));
  EXPECT_EQ(LazyKernel::exact_value(Lazy(q(-2, 7))), q(-2, 7));
  const std::vector<LazyKernel::Point> ring = {
      {Lazy(0.0), Lazy(0.0)}, {Lazy(q(1, 3)), Lazy(0.0)}, {Lazy(0.0), Lazy(q(1, 3))}};
  EXPECT_EQ(LazyKernel::twice_area(ring), q(1, 9));
  EXPECT_EQ(LazyKernel::area_sign(ring), 1);
  static_assert(std::is_same_v<ck::KernelFor_t<Lazy>, LazyKernel>);
}

// boolean_op<LazyKernel> (both overloads) is the exact kernel's operation:
// the same polygons, nesting and path, on rings whose crossings are
// rationals (1/3 steps) and with a hole.
TEST(Lazy, BooleanOperationsEqualTheExactKernels) {
  using ER = ck::Ring<Rational>;
  const ER a = {{q(0, 1), q(0, 1)}, {q(3, 1), q(0, 1)}, {q(3, 1), q(3, 1)}, {q(0, 1), q(3, 1)}};
  const ER hole = {{q(1, 1), q(1, 1)}, {q(1, 1), q(2, 1)}, {q(2, 1), q(2, 1)}, {q(2, 1), q(1, 1)}};
  const ER b = {{q(1, 3), q(-1, 1)}, {q(4, 1), q(7, 3)}, {q(-1, 1), q(5, 2)}};
  const ck::MultiPolygon<Rational> ea = {ck::Polygon<Rational>(a, {hole})};
  const ck::MultiPolygon<Rational> eb = {ck::Polygon<Rational>(b)};
  const auto la = ck::map_points(ea, ck::lazy_point), lb = ck::map_points(eb, ck::lazy_point);
  for (const bool convex : {true, false})  // the triangle takes the convex path unless told not to
    for (const auto op : {ck::BooleanOp::intersection, ck::BooleanOp::union_,
                          ck::BooleanOp::difference, ck::BooleanOp::xor_}) {
      ck::BooleanOptions o;
      o.convex_fast_path = convex;
      const auto e = ck::boolean_op<ck::ExactKernel>(op, ea, eb, o);
      const auto l = ck::boolean_op<LazyKernel>(op, la, lb, o);
      EXPECT_EQ(ck::map_points(l.polygons, ck::exact_point), e.polygons) << ck::to_string(op);
      EXPECT_EQ(l.parent, e.parent);
      EXPECT_EQ(l.parent_hole, e.parent_hole);
      EXPECT_EQ(l.path, e.path);
      if (!convex) {
        EXPECT_EQ(e.path, ck::BooleanPath::general);
      }
      const std::vector<ck::Ring<Lazy>> ra = {la[0].outer(), la[0].holes()[0]},
                                        rb = {lb[0].outer()};
      const auto r = ck::boolean_op<LazyKernel>(op, std::span<const ck::Ring<Lazy>>(ra),
                                                std::span<const ck::Ring<Lazy>>(rb), o);
      EXPECT_EQ(ck::map_points(r.polygons, ck::exact_point), e.polygons) << ck::to_string(op);
      EXPECT_EQ(r.path, e.path);
    }
}
