// The lazy exact kernel (issue 16): LazyKernel, whose numbers (Lazy) carry a
// double interval that always encloses their value, and their exact rational
// only when a decision needs it.
//
//   Lazy         a double (exact, no allocation: every input read from a
//                double, every small integer) or a node of the construction
//                DAG: an enclosing interval, the node's operands, and the
//                exact value computed on first demand and cached
//   LazyKernel   the Kernel over Lazy: predicates decide on intervals (on
//                doubles, by the float kernel's exact predicates) and fall
//                back to rationals only when the interval contains the
//                decision's boundary; constructions build nodes
//
// Every decision is the exact kernel's: the predicates' filters are
// certified (interval arithmetic in round-to-nearest with each bound
// widened by one ulp outward), and a construction's exact value is computed
// by the exact kernel's own formula, so a result's exact values are the
// exact kernel's, vertex for vertex. No GMP allocation happens for a value
// whose decisions the filters settle. Nodes are reference counted (atomic:
// results may cross threads) and released and evaluated without recursion,
// so a deep chain of constructions cannot overflow the stack.
//
// Scope: the line clippers (Cohen-Sutherland, Liang-Barsky, Cyrus-Beck,
// homogeneous), the polygon clipper (rectangle and convex windows, split and
// raw modes) with its simple-ring and validity tests, are instantiated for
// LazyKernel; the exact kernel's polygon clipping runs through it
// (kEvaluatesLazily). boolean_op<LazyKernel> (the polygon clipper's route
// for rings that cross) is the exact kernel's on the exact values. The
// homogeneous constructions (hpoint, hparam) and the in-circle /
// crossing-side predicates off the double fast path are evaluated eagerly
// in rationals.
#pragma once

#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "clipkit/core/kernel.hpp"

namespace clipkit {

namespace lazy_detail {

// A closed interval [lo, hi] of doubles enclosing a value (lo <= hi; the
// whole line when nothing better is known).
struct Interval {
  double lo, hi;
};
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline Interval whole() {
  return {-kInf, kInf};
}
// Bounds computed in round-to-nearest are within half an ulp of the exact
// bound (an overflow gives +-inf, an underflow a neighbour of 0): one step
// outward encloses it. NaN (inf - inf, 0 * inf) gives the whole line.
// The neighbouring doubles below and above x (std::nextafter without the
// libm call): -inf and +inf stay, 0 steps to the smallest subnormal.
inline double next_down(double x) {
  if (x == 0) return -std::numeric_limits<double>::denorm_min();
  if (!(x > -kInf)) return x;  // -inf (NaN is excluded by the callers)
  const auto b = std::bit_cast<std::uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? b - 1 : b + 1);
}
inline double next_up(double x) {
  return -next_down(-x);
}
inline Interval widened(double lo, double hi) {
  if (!(lo <= hi)) return whole();
  return {next_down(lo), next_up(hi)};
}
inline Interval add(Interval a, Interval b) {
  return widened(a.lo + b.lo, a.hi + b.hi);
}
inline Interval sub(Interval a, Interval b) {
  return widened(a.lo - b.hi, a.hi - b.lo);
}
inline Interval neg(Interval a) {
  return {-a.hi, -a.lo};
}
// The widened hull of four candidate bounds (a product's or a quotient's).
inline Interval hull4(const double (&p)[4]) {
  double lo = p[0], hi = p[0];
  for (double v : p) {
    if (std::isnan(v)) return whole();
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return widened(lo, hi);
}
inline Interval mul(Interval a, Interval b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return hull4(p);
}
inline Interval div(Interval a, Interval b) {
  if (!(b.lo > 0 || b.hi < 0)) return whole();  // the divisor may be 0
  const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return hull4(p);
}
// a narrowed to [lo, hi] (a known range of the exact value); unchanged when
// they do not meet (cannot happen for a true enclosure and a true range).
inline Interval within(Interval a, double lo, double hi) {
  const Interval r{std::max(a.lo, lo), std::min(a.hi, hi)};
  return r.lo <= r.hi ? r : a;
}

struct Rep;

// A number: `rep` null means exactly the double `d`, which lies in the
// float kernel's domain (0 or 2^-200 <= |d| <= 2^200), so that the float
// kernel's exact predicates apply; kOffDomain means exactly the double `d`,
// outside that domain; otherwise `d` is an approximation inside rep's
// interval (NaN when the interval is unbounded). Several values are in the
// domain exactly when the OR of their reps is 0.
struct Ref {
  double d = 0;
  Rep* rep = nullptr;
};
inline Rep* off_domain() {
  return reinterpret_cast<Rep*>(std::uintptr_t{1});
}
inline bool is_node(const Rep* r) {
  return reinterpret_cast<std::uintptr_t>(r) > 1;
}
inline Ref double_ref(double v) {
  return {v, FloatKernel::valid(v) ? nullptr : off_domain()};
}

struct Rep {
  std::atomic<std::uint32_t> refs{1};
  bool node_kids = false;  // some operand is a node (set when the node is made)
  Interval iv{};
  std::atomic<const Rational*> exact{nullptr};

  Rep() = default;
  Rep(const Rep&) = delete;
  Rep& operator=(const Rep&) = delete;
  virtual ~Rep() { delete exact.load(std::memory_order_relaxed); }
  virtual std::span<const Ref> kids() const { return {}; }
  // The exact value from the operands' exact values (nodes only; a leaf's
  // value is set when it is made).
  virtual Rational compute(const Rational* const* args) const = 0;
};

// A rational that is not a double: its value now, its interval from the
// nearest double.
struct RationalLeaf final : Rep {
  explicit RationalLeaf(const Rational& v) {
    const double d = round_to_double(v);
    iv = std::isfinite(d) ? widened(d, d) : whole();
    exact.store(new Rational(v), std::memory_order_relaxed);
  }
  Rational compute(const Rational* const*) const override {
    return *exact.load(std::memory_order_relaxed);
  }
};

// Node storage: a small per-thread cache of freed blocks per size (at most
// kPoolBlocks each, so a thread keeps at most a few hundred KiB after its
// calls return); a block freed on another thread joins that thread's cache.
struct FreeBlock {
  FreeBlock* next;
};
struct NodePoolCache {
  static constexpr std::size_t kClassBytes = 32;  // size classes of 32 bytes up to 256
  static constexpr std::size_t kClasses = 8;
  static constexpr std::size_t kBlocks = 512;  // per class: ~300 KiB per thread in use
  FreeBlock* head[kClasses] = {};
  std::size_t count[kClasses] = {};
  ~NodePoolCache();
  static std::size_t size_class(std::size_t bytes) {
    return (bytes + kClassBytes - 1) / kClassBytes - 1;
  }
};
inline thread_local NodePoolCache t_node_pool;

inline void* pool_allocate(std::size_t bytes) {
  const std::size_t c = NodePoolCache::size_class(bytes);
  if (c >= NodePoolCache::kClasses) return ::operator new(bytes);
  NodePoolCache& pool = t_node_pool;
  if (FreeBlock* b = pool.head[c]) {
    pool.head[c] = b->next;
    --pool.count[c];
    return b;
  }
  return ::operator new((c + 1) * NodePoolCache::kClassBytes);
}
inline void pool_free(void* p, std::size_t bytes) noexcept {
  const std::size_t c = NodePoolCache::size_class(bytes);
  NodePoolCache& pool = t_node_pool;
  if (c >= NodePoolCache::kClasses || pool.count[c] >= NodePoolCache::kBlocks) {
    ::operator delete(p);
    return;
  }
  auto* b = static_cast<FreeBlock*>(p);
  b->next = pool.head[c];
  pool.head[c] = b;
  ++pool.count[c];
}

// A construction node of N operands; fn computes its exact value.
template <std::size_t N>
struct Node final : Rep {
  static void* operator new(std::size_t bytes) { return pool_allocate(bytes); }
  static void operator delete(void* p, std::size_t bytes) noexcept { pool_free(p, bytes); }
  std::array<Ref, N> k;
  Rational (*fn)(const Rational* const*);
  std::span<const Ref> kids() const override { return {k.data(), N}; }
  Rational compute(const Rational* const* args) const override { return fn(args); }
};

inline void retain(Rep* r) {
  if (is_node(r)) r->refs.fetch_add(1, std::memory_order_relaxed);
}
// Whether dropping one reference to node r leaves none. A count of 1 read
// here is the caller's own reference, the only one: no other thread holds
// one to copy from, so it cannot change, and the atomic read-modify-write
// (the costly part, a locked instruction) is skipped. The acquire load, like
// the decrement's acquire, orders the other owners' earlier releases before
// the node's destruction.
inline bool drop_last(Rep* r) {
  return r->refs.load(std::memory_order_acquire) == 1 ||
         r->refs.fetch_sub(1, std::memory_order_acq_rel) == 1;
}
// Destroys a node whose last reference was dropped; one with node operands
// releases them in the same loop (an explicit stack: no recursion however
// deep the DAG).
void release_slow(Rep* r);
inline void release(Rep* r) {
  if (is_node(r) && drop_last(r)) release_slow(r);
}
// The exact value of r, computed (operands first, without recursion) and
// cached on first demand. Thread-safe: concurrent callers may both compute;
// one result is kept.
const Rational& force(const Rep* r);

}  // namespace lazy_detail

// A lazy exact number (see the top of the file). Copies share the node.
class Lazy {
 public:
  Lazy() = default;                                            // 0
  Lazy(int v) : r_{static_cast<double>(v), nullptr} {}         // NOLINT: Param(0), Param(1)
  explicit Lazy(double v) : r_(lazy_detail::double_ref(v)) {}  // v finite (the kernel checks)
  explicit Lazy(const Rational& v) {
    double d = 0;
    if (ExactKernel::as_double(v, d)) {
      r_ = lazy_detail::double_ref(d);
    } else if (const double n = round_to_double(v);
               std::isfinite(n) && rational_from_double(n) == v) {
      r_ = lazy_detail::double_ref(n);  // a double outside the float kernel's range
    } else {
      auto* leaf = new lazy_detail::RationalLeaf(v);
      r_ = {std::isfinite(n) ? n : std::nan(""), leaf};
    }
  }
  Lazy(const Lazy& o) : r_(o.r_) { lazy_detail::retain(r_.rep); }
  Lazy(Lazy&& o) noexcept : r_(o.r_) { o.r_ = {}; }
  Lazy& operator=(const Lazy& o) {
    lazy_detail::retain(o.r_.rep);
    lazy_detail::release(r_.rep);
    r_ = o.r_;
    return *this;
  }
  Lazy& operator=(Lazy&& o) noexcept {
    if (this != &o) {
      lazy_detail::release(r_.rep);
      r_ = o.r_;
      o.r_ = {};
    }
    return *this;
  }
  ~Lazy() { lazy_detail::release(r_.rep); }

  // Exactly a double (no node).
  bool is_double() const { return !lazy_detail::is_node(r_.rep); }
  // A double in the float kernel's domain.
  bool is_float() const { return r_.rep == nullptr; }
  // The double it is, or an approximation (exact for a double; otherwise
  // inside the interval, the exact value rounded when that is unbounded).
  double approx() const {
    if (!std::isnan(r_.d)) return r_.d;
    return round_to_double(exact());
  }
  lazy_detail::Interval interval() const {
    return lazy_detail::is_node(r_.rep) ? r_.rep->iv : lazy_detail::Interval{r_.d, r_.d};
  }
  // The exact value (computed on first demand for a node).
  Rational exact() const {
    return lazy_detail::is_node(r_.rep) ? lazy_detail::force(r_.rep) : rational_from_double(r_.d);
  }
  // Whether the exact value is already known without a computation.
  bool exact_known() const {
    return !lazy_detail::is_node(r_.rep) ||
           r_.rep->exact.load(std::memory_order_acquire) != nullptr;
  }
  const lazy_detail::Ref& ref() const { return r_; }

  // A node of N operands with interval iv and exact evaluator fn.
  template <std::size_t N>
  static Lazy node(const std::array<const Lazy*, N>& ops, lazy_detail::Interval iv,
                   Rational (*fn)(const Rational* const*)) {
    auto* n = new lazy_detail::Node<N>();
    bool node_kids = false;
    for (std::size_t i = 0; i < N; ++i) {
      n->k[i] = ops[i]->r_;
      lazy_detail::retain(n->k[i].rep);
      node_kids |= lazy_detail::is_node(n->k[i].rep);
    }
    n->node_kids = node_kids;
    n->iv = iv;
    n->fn = fn;
    Lazy out;
    const bool bounded = std::isfinite(iv.lo) && std::isfinite(iv.hi);
    out.r_ = {bounded ? iv.lo + (iv.hi - iv.lo) / 2 : std::nan(""), n};
    return out;
  }

  friend bool operator==(const Lazy& a, const Lazy& b);
  friend bool operator==(const Lazy& a, const Rational& b) { return a.exact() == b; }
  friend std::ostream& operator<<(std::ostream& os, const Lazy& v) {
    return os << to_string(v.exact());
  }

 private:
  lazy_detail::Ref r_{};
};

// ---------------------------------------------------------------------------
// LazyKernel
// ---------------------------------------------------------------------------
struct LazyKernel {
  using FT = Lazy;
  using Param = Lazy;
  using Point = Point2<Lazy>;
  using HP = HPoint<Lazy>;
  static constexpr std::string_view name = "lazy";

  // Input: every finite double and every rational.
  static bool valid(const Lazy& v) { return !v.is_double() || std::isfinite(v.approx()); }
  static void validate(const Lazy& v, std::string_view where) {
    if (!valid(v)) detail::out_of_domain(where, format_double(v.approx()), "is not finite");
  }
  static Lazy from_rational(const Rational& v, int /*frac_bits*/, std::string_view = {},
                            bool = false) {
    return Lazy(v);
  }
  static Lazy from_double(double v, int /*frac_bits*/, std::string_view where = {}) {
    if (!std::isfinite(v)) detail::out_of_domain(where, format_double(v), "is not finite");
    return Lazy(v);
  }
  static Rational to_rational(const Lazy& v, int /*frac_bits*/) { return v.exact(); }
  static double to_double(const Lazy& v, int /*frac_bits*/) {
    return v.is_double() ? v.approx() : round_to_double(v.exact());
  }
  static double param_to_double(const Lazy& t) { return to_double(t, 0); }

  // The kernel value (see FloatKernel::read): nothing to carry.
  Lazy read(const Rational& v, std::string_view = {}, bool = false) const { return Lazy(v); }
  Lazy read(double v, std::string_view where = {}) const { return from_double(v, 0, where); }
  static LazyKernel with_grid(int /*bits*/) { return {}; }
  Rational value(const Lazy& v) const { return v.exact(); }
  double approx(const Lazy& v) const { return to_double(v, 0); }
  int grid_bits() const { return 0; }
  static constexpr bool kGridded = false;

  // Exact values (see FloatKernel::exact_value): every rational is one.
  static Rational exact_value(const Lazy& v) { return v.exact(); }
  static Lazy nearest(const Rational& v) { return Lazy(v); }
  static std::optional<double> as_float(const Lazy& v) {
    if (v.is_float()) return v.approx();
    if (v.is_double()) return std::nullopt;
    return ExactKernel::as_float(v.exact());
  }
  static std::optional<Lazy> exactly(const Rational& v) { return Lazy(v); }
  static Lazy nearest_valid(const Rational& v) { return Lazy(v); }
  static Rational construction_bound(double /*m*/) { return Rational(0); }
  static double construction_error(double /*m*/) { return 0; }
  static constexpr bool kNearestConstructions = true;  // (exact)
  static constexpr bool kNearestParams = true;
  static double snap_unit(double /*mag*/) { return 0.0; }  // never snaps

  // ---- predicates ----
  CLIPKIT_ALWAYS_INLINE static int compare(const Lazy& a, const Lazy& b) {
    if (a.is_double() && b.is_double()) {
      const double x = a.ref().d, y = b.ref().d;
      return (x > y) - (x < y);
    }
    const auto ia = a.interval(), ib = b.interval();
    if (ia.hi < ib.lo) return -1;
    if (ia.lo > ib.hi) return 1;
    return compare_overlapping(a, b);
  }
  // compare() when the intervals meet: equal point intervals are equal,
  // anything else is decided on the exact values.
  static int compare_overlapping(const Lazy& a, const Lazy& b);
  static int sign(const Lazy& v) { return compare(v, Lazy()); }
  static Lazy neg(const Lazy& v);
  // Doubles in the float kernel's domain (the OR of the tags is 0): the
  // float kernel's exact predicate; otherwise intervals, then rationals.
  CLIPKIT_ALWAYS_INLINE static int diff_det_sign(const Lazy& a0, const Lazy& a1, const Lazy& b0,
                                                 const Lazy& b1, const Lazy& c0, const Lazy& c1,
                                                 const Lazy& d0, const Lazy& d1) {
    const auto tag = [](const Lazy& v) { return reinterpret_cast<std::uintptr_t>(v.ref().rep); };
    if ((tag(a0) | tag(a1) | tag(b0) | tag(b1) | tag(c0) | tag(c1) | tag(d0) | tag(d1)) == 0)
      return FloatKernel::diff_det_sign(a0.ref().d, a1.ref().d, b0.ref().d, b1.ref().d, c0.ref().d,
                                        c1.ref().d, d0.ref().d, d1.ref().d);
    return diff_det_sign_general(a0, a1, b0, b1, c0, c1, d0, d1);
  }
  static int diff_det_sign_general(const Lazy& a0, const Lazy& a1, const Lazy& b0, const Lazy& b1,
                                   const Lazy& c0, const Lazy& c1, const Lazy& d0, const Lazy& d1);
  static int orient_crossing(const Point& a0, const Point& a1, const Point& b0, const Point& b1,
                             const Point& c0, const Point& c1);
  static int incircle(const Point& a, const Point& b, const Point& c, const Point& d);
  static Rational twice_area(std::span<const Point> r);
  static int area_sign(std::span<const Point> r);

  // Every predicate may need rationals: algorithms evaluate only those they
  // need (the exact kernel's paths).
  static constexpr bool kCheapPredicates = false;
  static constexpr bool kExactConstructions = true;
  static constexpr bool kMonotoneRounding = true;  // (nothing is rounded)

  // ---- constructions: nodes ----
  static Lazy y_at_x(const Point& p, const Point& q, const Lazy& x);
  static Lazy x_at_y(const Point& p, const Point& q, const Lazy& y);
  static Lazy param_x(const Point& p, const Point& q, const Lazy& x);
  static Lazy param_y(const Point& p, const Point& q, const Lazy& y);
  static Point intersect_lines(const Point& p, const Point& q, const Point& a, const Point& b);
  static Point crossing_point(const Point& p, const Point& q, const Point& a, const Point& b) {
    return intersect_lines(p, q, a, b);
  }
  static Lazy param_line(const Point& p, const Point& q, const Point& a, const Point& b);
  // Eager (first step): the exact kernel's on the exact values.
  static HP hpoint(const HP& p, const HP& q, int plane);
  static Lazy hparam(const HP& p, const HP& q, int plane);
};

inline bool operator==(const Lazy& a, const Lazy& b) {
  return LazyKernel::compare(a, b) == 0;
}
inline bool operator<(const Lazy& a, const Lazy& b) {
  return LazyKernel::compare(a, b) < 0;
}
inline bool operator>(const Lazy& a, const Lazy& b) {
  return LazyKernel::compare(a, b) > 0;
}
inline bool operator<=(const Lazy& a, const Lazy& b) {
  return LazyKernel::compare(a, b) <= 0;
}
inline bool operator>=(const Lazy& a, const Lazy& b) {
  return LazyKernel::compare(a, b) >= 0;
}

template <>
struct KernelFor<Lazy> {
  using type = LazyKernel;
};

// A point of rationals as lazy numbers, and a lazy point's exact value.
inline Point2<Lazy> lazy_point(const Point2<Rational>& p) {
  return {Lazy(p.x), Lazy(p.y)};
}
inline Point2<Rational> exact_point(const Point2<Lazy>& p) {
  return {p.x.exact(), p.y.exact()};
}

// Kernels whose algorithms evaluate through LazyKernel where one is
// instantiated for it (the input read as lazy numbers, the result's exact
// values returned: the same result, vertex for vertex): the exact kernel.
// Such an algorithm's options say where (PolygonClipOptions::lazy).
template <class K>
inline constexpr bool kEvaluatesLazily = false;
template <>
inline constexpr bool kEvaluatesLazily<ExactKernel> = true;

}  // namespace clipkit
