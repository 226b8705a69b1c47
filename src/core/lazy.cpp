// The lazy exact kernel (include/clipkit/core/lazy.hpp).
#include "clipkit/core/lazy.hpp"

#include "clipkit/core/gmp_memory.hpp"

#include <algorithm>
#include <optional>

namespace clipkit {

namespace lazy_detail {

namespace {

// A small stack that lives on the C++ stack until it outgrows it.
template <class T>
class WorkStack {
 public:
  void push(T v) {
    if (n_ < kInline) {
      inline_[n_++] = v;
    } else {
      more_.push_back(v);
    }
  }
  bool empty() const { return n_ == 0 && more_.empty(); }
  T& top() { return more_.empty() ? inline_[n_ - 1] : more_.back(); }
  void pop() {
    if (!more_.empty())
      more_.pop_back();
    else
      --n_;
  }

 private:
  static constexpr std::size_t kInline = 32;
  T inline_[kInline];
  std::size_t n_ = 0;
  std::vector<T> more_;
};

}  // namespace

NodePoolCache::~NodePoolCache() {
  for (std::size_t c = 0; c < kClasses; ++c) {
    for (FreeBlock* h = head[c]; h;) {
      FreeBlock* n = h->next;
      ::operator delete(static_cast<void*>(h));
      h = n;
    }
    // Frees after this (a node released by a static object's destructor)
    // go straight to the heap.
    head[c] = nullptr;
    count[c] = kBlocks;
  }
}

void release_slow(Rep* r) {
  if (!r->node_kids) {  // the usual case: operands that are doubles
    delete r;
    return;
  }
  WorkStack<Rep*> dead;
  dead.push(r);
  while (!dead.empty()) {
    Rep* x = dead.top();
    dead.pop();
    for (const Ref& k : x->kids())
      if (is_node(k.rep) && drop_last(k.rep)) dead.push(k.rep);
    delete x;  // (a node's destructor does not touch its operands)
  }
}

const Rational& force(const Rep* r) {
  if (const Rational* e = r->exact.load(std::memory_order_acquire)) return *e;
  WorkStack<const Rep*> pending;  // nodes whose value is still to compute
  pending.push(r);
  while (!pending.empty()) {
    const Rep* x = pending.top();
    if (x->exact.load(std::memory_order_acquire)) {
      pending.pop();
      continue;
    }
    const auto kids = x->kids();
    bool ready = true;
    for (const Ref& k : kids)
      if (is_node(k.rep) && !k.rep->exact.load(std::memory_order_acquire)) {
        pending.push(k.rep);
        ready = false;
      }
    if (!ready) continue;
    // Every operand's value is known: compute this node's.
    // (An inline double's rational is made only for the operands that are
    // doubles.)
    std::array<std::optional<Rational>, 8> doubles;
    std::array<const Rational*, 8> args{};
    for (std::size_t i = 0; i < kids.size(); ++i) {
      if (is_node(kids[i].rep)) {
        args[i] = kids[i].rep->exact.load(std::memory_order_acquire);
      } else {
        args[i] = &doubles[i].emplace(rational_from_double(kids[i].d));
      }
    }
    auto* v = new Rational(x->compute(args.data()));
    const Rational* expected = nullptr;
    if (!const_cast<Rep*>(x)->exact.compare_exchange_strong(expected, v, std::memory_order_acq_rel))
      delete v;  // another thread was first: same value
    pending.pop();
  }
  return *r->exact.load(std::memory_order_acquire);
}

}  // namespace lazy_detail

namespace {

using lazy_detail::Interval;

Interval iv(const Lazy& v) {
  return v.interval();
}
// Every value a double in the float kernel's domain (the OR of the tags).
bool all_float(std::initializer_list<const Lazy*> vs) {
  std::uintptr_t tags = 0;
  for (const Lazy* v : vs) tags |= reinterpret_cast<std::uintptr_t>(v->ref().rep);
  return tags == 0;
}
// The range of a coordinate between two values (both included).
Interval hull(const Lazy& a, const Lazy& b) {
  const Interval x = iv(a), y = iv(b);
  return {std::min(x.lo, y.lo), std::max(x.hi, y.hi)};
}
Point2<Rational> exact_point(const Rational* const* a, int i) {
  return {*a[i], *a[i + 1]};
}
Point2<double> dpt(const LazyKernel::Point& p) {
  return {p.x.approx(), p.y.approx()};
}

// [v - e, v + e] with each bound one double outward (their own rounding).
Interval around(double v, double e) {
  return {lazy_detail::next_down(v - e), lazy_detail::next_up(v + e)};
}

// v1 + (u - u1)(v2 - v1)/(u2 - u1) as an interval, within [v1, v2]'s hull
// (the caller's precondition: u between u1 and u2).
//
// Doubles in the float kernel's domain: evaluated once in doubles. The three
// differences, the product and the quotient each round once (relative error
// u = 2^-53; no underflow or overflow in this domain: nonzero differences
// are at least 2^-252, products at least 2^-504, quotients below 2^654), so
// the term T~ is within (1 + u)^4 / (1 - u) - 1 < 5.001u of T relatively,
// and the final sum rounds once more: |r~ - r| <= 5.001u|T~| + 1.0001u|r~|,
// which 6u(|T~| + |r~|) covers. Otherwise interval arithmetic.
[[gnu::noinline]] Interval coord_iv_general(const Lazy& u1, const Lazy& v1, const Lazy& u2,
                                            const Lazy& v2, const Lazy& u) {
  using namespace lazy_detail;
  const Interval h = hull(v1, v2);
  const Interval r =
      add(iv(v1), mul(sub(iv(u), iv(u1)), div(sub(iv(v2), iv(v1)), sub(iv(u2), iv(u1)))));
  return within(r, h.lo, h.hi);
}
inline Interval coord_iv(const Lazy& u1, const Lazy& v1, const Lazy& u2, const Lazy& v2,
                         const Lazy& u) {
  using namespace lazy_detail;
  if (all_float({&u1, &v1, &u2, &v2, &u})) {
    const double a = v1.ref().d, b = v2.ref().d;
    const double t = (u.ref().d - u1.ref().d) * (b - a) / (u2.ref().d - u1.ref().d);
    const double r = a + t;
    if (std::isfinite(r))
      return within(around(r, 0x1.8p-51 * (std::fabs(t) + std::fabs(r))), std::min(a, b),
                    std::max(a, b));
  }
  return coord_iv_general(u1, v1, u2, v2, u);
}
// (x - a)/(b - a) as an interval, within [0, 1] (x between a and b). Doubles
// in the float kernel's domain: three roundings, relative error < 3.001u, which
// 4u covers (see coord_iv).
[[gnu::noinline]] Interval param_iv_general(const Lazy& a, const Lazy& b, const Lazy& x) {
  using namespace lazy_detail;
  return within(div(sub(iv(x), iv(a)), sub(iv(b), iv(a))), 0.0, 1.0);
}
inline Interval param_iv(const Lazy& a, const Lazy& b, const Lazy& x) {
  using namespace lazy_detail;
  if (all_float({&a, &b, &x})) {
    const double t = (x.ref().d - a.ref().d) / (b.ref().d - a.ref().d);
    if (std::isfinite(t)) return within(around(t, 0x1p-51 * std::fabs(t)), 0.0, 1.0);
  }
  return param_iv_general(a, b, x);
}

}  // namespace

int LazyKernel::compare_overlapping(const Lazy& a, const Lazy& b) {
  const auto ia = a.interval(), ib = b.interval();
  if (ia.lo == ia.hi && ib.lo == ib.hi) return 0;  // both exactly that double
  const int c = cmp(a.exact(), b.exact());         // (GMP's cmp: any sign, not only +-1)
  return (c > 0) - (c < 0);
}

Lazy LazyKernel::neg(const Lazy& v) {
  if (v.is_double()) return Lazy(-v.approx());  // (the same domain tag)
  return Lazy::node<1>({&v}, lazy_detail::neg(iv(v)),
                       [](const Rational* const* a) { return Rational(-*a[0]); });
}

int LazyKernel::diff_det_sign_general(const Lazy& a0, const Lazy& a1, const Lazy& b0,
                                      const Lazy& b1, const Lazy& c0, const Lazy& c1,
                                      const Lazy& d0, const Lazy& d1) {
  using namespace lazy_detail;
  const Interval det = sub(mul(sub(iv(a0), iv(a1)), sub(iv(b0), iv(b1))),
                           mul(sub(iv(c0), iv(c1)), sub(iv(d0), iv(d1))));
  if (det.lo > 0) return 1;
  if (det.hi < 0) return -1;
  return ExactKernel::diff_det_sign(a0.exact(), a1.exact(), b0.exact(), b1.exact(), c0.exact(),
                                    c1.exact(), d0.exact(), d1.exact());
}

int LazyKernel::orient_crossing(const Point& a0, const Point& a1, const Point& b0, const Point& b1,
                                const Point& c0, const Point& c1) {
  if (all_float(
          {&a0.x, &a0.y, &a1.x, &a1.y, &b0.x, &b0.y, &b1.x, &b1.y, &c0.x, &c0.y, &c1.x, &c1.y}))
    return FloatKernel::orient_crossing(dpt(a0), dpt(a1), dpt(b0), dpt(b1), dpt(c0), dpt(c1));
  return ExactKernel::orient_crossing(exact_point(a0), exact_point(a1), exact_point(b0),
                                      exact_point(b1), exact_point(c0), exact_point(c1));
}

int LazyKernel::incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
  if (all_float({&a.x, &a.y, &b.x, &b.y, &c.x, &c.y, &d.x, &d.y}))
    return FloatKernel::incircle(dpt(a), dpt(b), dpt(c), dpt(d));
  return ExactKernel::incircle(exact_point(a), exact_point(b), exact_point(c), exact_point(d));
}

Rational LazyKernel::twice_area(std::span<const Point> r) {
  return detail::twice_area_rational(r, [](const Lazy& v) { return v.exact(); });
}

int LazyKernel::area_sign(std::span<const Point> r) {
  bool doubles = true;
  for (const auto& p : r) doubles = doubles && all_float({&p.x, &p.y});
  if (doubles) {
    std::vector<Point2<double>> d;
    d.reserve(r.size());
    for (const auto& p : r) d.push_back(dpt(p));
    return FloatKernel::area_sign(d);
  }
  // Interval filter: the shoelace sum about a double origin near the ring
  // (the first vertex's approximation), in certified interval arithmetic.
  using namespace lazy_detail;
  const auto origin = [](const Lazy& v) {
    const double d = v.ref().d;
    return std::isfinite(d) ? d : 0.0;
  };
  const Interval ox{origin(r[0].x), origin(r[0].x)}, oy{origin(r[0].y), origin(r[0].y)};
  Interval sum{0, 0};
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = r[i];
    const Point& b = r[i + 1 == n ? 0 : i + 1];
    const Interval ax = sub(iv(a.x), ox), ay = sub(iv(a.y), oy);
    const Interval bx = sub(iv(b.x), ox), by = sub(iv(b.y), oy);
    sum = add(sum, sub(mul(ax, by), mul(ay, bx)));
  }
  if (sum.lo > 0) return 1;
  if (sum.hi < 0) return -1;
  return sgn(twice_area(r));
}

Lazy LazyKernel::y_at_x(const Point& p, const Point& q, const Lazy& x) {
  return Lazy::node<5>({&p.x, &p.y, &q.x, &q.y, &x}, coord_iv(p.x, p.y, q.x, q.y, x),
                       [](const Rational* const* a) {
                         return ExactKernel::y_at_x(exact_point(a, 0), exact_point(a, 2), *a[4]);
                       });
}

Lazy LazyKernel::x_at_y(const Point& p, const Point& q, const Lazy& y) {
  return Lazy::node<5>({&p.x, &p.y, &q.x, &q.y, &y}, coord_iv(p.y, p.x, q.y, q.x, y),
                       [](const Rational* const* a) {
                         return ExactKernel::x_at_y(exact_point(a, 0), exact_point(a, 2), *a[4]);
                       });
}

Lazy LazyKernel::param_x(const Point& p, const Point& q, const Lazy& x) {
  return Lazy::node<3>({&p.x, &q.x, &x}, param_iv(p.x, q.x, x), [](const Rational* const* a) {
    return ExactKernel::param_x({*a[0], Rational(0)}, {*a[1], Rational(0)}, *a[2]);
  });
}

Lazy LazyKernel::param_y(const Point& p, const Point& q, const Lazy& y) {
  return Lazy::node<3>({&p.y, &q.y, &y}, param_iv(p.y, q.y, y), [](const Rational* const* a) {
    return ExactKernel::param_y({Rational(0), *a[0]}, {Rational(0), *a[1]}, *a[2]);
  });
}

namespace {

// The crossing parameter t of line pq with line ab, as an interval:
// cross(a - p, b - a) / cross(q - p, b - a).
Interval crossing_t(const LazyKernel::Point& p, const LazyKernel::Point& q,
                    const LazyKernel::Point& a, const LazyKernel::Point& b) {
  using namespace lazy_detail;
  const Interval bax = sub(iv(b.x), iv(a.x)), bay = sub(iv(b.y), iv(a.y));
  const Interval num = sub(mul(sub(iv(a.x), iv(p.x)), bay), mul(sub(iv(a.y), iv(p.y)), bax));
  const Interval den = sub(mul(sub(iv(q.x), iv(p.x)), bay), mul(sub(iv(q.y), iv(p.y)), bax));
  return div(num, den);
}

}  // namespace

LazyKernel::Point LazyKernel::intersect_lines(const Point& p, const Point& q, const Point& a,
                                              const Point& b) {
  using namespace lazy_detail;
  // The crossing lies on segment pq (the precondition): t in [0, 1].
  const Interval t = within(crossing_t(p, q, a, b), 0.0, 1.0);
  const Interval hx = hull(p.x, q.x), hy = hull(p.y, q.y);
  const Interval x = within(add(iv(p.x), mul(t, sub(iv(q.x), iv(p.x)))), hx.lo, hx.hi);
  const Interval y = within(add(iv(p.y), mul(t, sub(iv(q.y), iv(p.y)))), hy.lo, hy.hi);
  // The exact kernel's formula, p + t (q - p) with t = param_line(p, q, a,
  // b), as three nodes: t, and each coordinate from t, so that forcing both
  // coordinates computes t once (rationals are canonical: the same values).
  const Lazy tn = Lazy::node<8>(
      {&p.x, &p.y, &q.x, &q.y, &a.x, &a.y, &b.x, &b.y}, t, [](const Rational* const* v) {
        return ExactKernel::param_line(exact_point(v, 0), exact_point(v, 2), exact_point(v, 4),
                                       exact_point(v, 6));
      });
  const auto at = [](const Rational* const* v) {
    Rational r = *v[0] + *v[2] * (*v[1] - *v[0]);
    gmp_memory::check();
    return r;
  };
  return {Lazy::node<3>({&p.x, &q.x, &tn}, x, at), Lazy::node<3>({&p.y, &q.y, &tn}, y, at)};
}

Lazy LazyKernel::param_line(const Point& p, const Point& q, const Point& a, const Point& b) {
  return Lazy::node<8>({&p.x, &p.y, &q.x, &q.y, &a.x, &a.y, &b.x, &b.y},
                       lazy_detail::within(crossing_t(p, q, a, b), 0.0, 1.0),
                       [](const Rational* const* v) {
                         return ExactKernel::param_line(exact_point(v, 0), exact_point(v, 2),
                                                        exact_point(v, 4), exact_point(v, 6));
                       });
}

namespace {
ExactKernel::HP exact_hp(const LazyKernel::HP& h) {
  ExactKernel::HP out;
  for (int i = 0; i < 4; ++i) out[i] = h[i].exact();
  return out;
}
}  // namespace

LazyKernel::HP LazyKernel::hpoint(const HP& p, const HP& q, int plane) {
  const ExactKernel::HP e = ExactKernel::hpoint(exact_hp(p), exact_hp(q), plane);
  HP out;
  for (int i = 0; i < 4; ++i) out[i] = Lazy(e[i]);
  return out;
}

Lazy LazyKernel::hparam(const HP& p, const HP& q, int plane) {
  return Lazy(ExactKernel::hparam(exact_hp(p), exact_hp(q), plane));
}

}  // namespace clipkit
