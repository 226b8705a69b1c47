#include "cases.hpp"

#include <algorithm>

namespace clipkit::cli {

long CaseRng::uniform(long lo, long hi) {
  const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1;
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;  // multiple of range
  std::uint64_t v;
  do v = g_();
  while (v >= limit);
  return lo + static_cast<long>(v % range);
}

namespace {

using P = Point2<Rational>;

Rational pow2(long k) {
  Rational r(1);
  if (k >= 0)
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
  else
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
  return r;
}

Rational pow10(long k) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(k < 0 ? -k : k));
  Rational r = k >= 0 ? Rational(p) : Rational(mpz_class(1), p);
  r.canonicalize();
  return r;
}

Rational ratio(long p, long q) {
  Rational r(p, q);
  r.canonicalize();
  return r;
}

// A decimal with up to 3 fraction digits in [-lim, lim].
Rational decimal(CaseRng& rng, long lim) {
  static constexpr long kScale[] = {10, 100, 1000};
  const long s = kScale[rng.uniform(0, 2)];
  return ratio(rng.uniform(-lim * s, lim * s), s);
}

// A p/q rational (q not a power of two most of the time) in [-lim, lim].
Rational fraction(CaseRng& rng, long lim) {
  const long q = rng.uniform(2, 12);
  return ratio(rng.uniform(-lim * q, lim * q), q);
}

// The scale every coordinate of a case is multiplied by: mostly 1.
Rational random_scale(CaseRng& rng) {
  const long r = rng.uniform(0, 99);
  if (r < 5) return pow2(rng.uniform(-150, 150));
  if (r < 8) return pow10(rng.uniform(-30, 30));
  return Rational(1);
}

// Pushes b far away along the line ab (a long segment with a far endpoint).
void maybe_far(CaseRng& rng, Segment2<Rational>& s, int percent) {
  if (!rng.percent(percent) || s.a == s.b) return;
  const Rational f = pow2(rng.uniform(10, 120));
  s.b = {s.a.x + (s.b.x - s.a.x) * f, s.a.y + (s.b.y - s.a.y) * f};
  if (rng.percent(50)) std::swap(s.a, s.b);
}

void scale(Segment2<Rational>& s, const Rational& f) {
  for (P* p : {&s.a, &s.b}) {
    p->x *= f;
    p->y *= f;
  }
}

// One coordinate near an axis-aligned window [lo, hi].
Rational rect_coordinate(CaseRng& rng, const Rational& lo, const Rational& hi) {
  const long r = rng.uniform(0, 99);
  if (r < 40) return Rational(rng.uniform(-6, 6));
  if (r < 65) return rng.percent(50) ? lo : hi;
  if (r < 72) {
    const Rational d = pow2(-rng.uniform(1, 30));
    return (rng.percent(50) ? lo : hi) + (rng.percent(50) ? d : Rational(-d));
  }
  if (r < 82) return decimal(rng, 6);
  if (r < 87) return fraction(rng, 6);
  return lo + (hi - lo) * ratio(rng.uniform(0, 8), 8);
}

P rect_corner(CaseRng& rng, const Box2<Rational>& w) {
  return {rng.percent(50) ? w.xmin : w.xmax, rng.percent(50) ? w.ymin : w.ymax};
}

Rational small_multiplier(CaseRng& rng) {
  static const Rational kM[] = {ratio(1, 2), Rational(1), Rational(2), ratio(3, 2)};
  return kM[rng.uniform(0, 3)];
}

// Exact convex hull (counter-clockwise, no collinear vertices): monotone chain.
std::vector<P> convex_hull(std::vector<P> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const P& a, const P& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const P& o, const P& a, const P& b) {
    return sgn(Rational((a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)));
  };
  std::vector<P> h(2 * pts.size());
  std::size_t k = 0;
  for (const P& p : pts) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
    h[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

RectCase random_rect_case(CaseRng& rng) {
  RectCase c;
  Box2<Rational>& w = c.window;
  if (rng.percent(10)) {
    w.xmin = decimal(rng, 4);
    w.xmax = w.xmin + ratio(rng.uniform(1, 60), 10);
    w.ymin = decimal(rng, 4);
    w.ymax = w.ymin + ratio(rng.uniform(1, 60), 10);
  } else {
    w.xmin = Rational(rng.uniform(-4, 2));
    w.xmax = w.xmin + rng.uniform(1, 4);
    w.ymin = Rational(rng.uniform(-4, 2));
    w.ymax = w.ymin + rng.uniform(1, 4);
  }
  auto point = [&] {
    return P{rect_coordinate(rng, w.xmin, w.xmax), rect_coordinate(rng, w.ymin, w.ymax)};
  };
  Segment2<Rational>& s = c.segment;
  s.a = point();
  s.b = point();
  const long shape = rng.uniform(0, 99);
  if (shape < 10) {
    s.b = s.a;  // zero length
  } else if (shape < 22) {
    if (rng.percent(50))  // axis-parallel
      s.b.x = s.a.x;
    else
      s.b.y = s.a.y;
  } else if (shape < 30) {  // along an edge line
    if (rng.percent(50))
      s.a.x = s.b.x = rng.percent(50) ? w.xmin : w.xmax;
    else
      s.a.y = s.b.y = rng.percent(50) ? w.ymin : w.ymax;
  } else if (shape < 36) {  // through a corner
    const P k = rect_corner(rng, w);
    P d{Rational(rng.uniform(-3, 3)), Rational(rng.uniform(-3, 3))};
    if (sgn(d.x) == 0 && sgn(d.y) == 0) d.x = 1;
    const Rational f = small_multiplier(rng), g = small_multiplier(rng);
    s.a = {k.x + d.x * f, k.y + d.y * f};
    s.b = {k.x - d.x * g, k.y - d.y * g};
  } else if (shape < 42) {
    (rng.percent(50) ? s.a : s.b) = rect_corner(rng, w);
  }
  maybe_far(rng, s, 4);
  const Rational f = random_scale(rng);
  if (f != 1) {
    scale(s, f);
    w.xmin *= f;
    w.ymin *= f;
    w.xmax *= f;
    w.ymax *= f;
  }
  if (rng.percent(50)) std::swap(s.a, s.b);
  return c;
}

ConvexCase random_convex_case(CaseRng& rng) {
  ConvexCase c;
  std::vector<P> hull;
  while (hull.size() < 3) {
    const long n = rng.uniform(3, 7), lim = rng.percent(30) ? 2 : 4;
    std::vector<P> pts;
    for (long i = 0; i < n; ++i) {
      if (rng.percent(15))
        pts.push_back({decimal(rng, lim), decimal(rng, lim)});
      else
        pts.push_back({Rational(rng.uniform(-lim, lim)), Rational(rng.uniform(-lim, lim))});
    }
    hull = convex_hull(std::move(pts));
  }
  const std::size_t n = hull.size();
  auto on_edge = [&](std::size_t i, const Rational& t) {
    const P& a = hull[i % n];
    const P& b = hull[(i + 1) % n];
    return P{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
  };
  auto point = [&]() -> P {
    const long r = rng.uniform(0, 99);
    if (r < 35) return {Rational(rng.uniform(-6, 6)), Rational(rng.uniform(-6, 6))};
    if (r < 55) return hull[static_cast<std::size_t>(rng.uniform(0, static_cast<long>(n) - 1))];
    if (r < 70)
      return on_edge(static_cast<std::size_t>(rng.uniform(0, static_cast<long>(n) - 1)),
                     ratio(rng.uniform(0, 4), 4));
    if (r < 80) return {decimal(rng, 6), decimal(rng, 6)};
    if (r < 85) return {fraction(rng, 6), fraction(rng, 6)};
    const P& a = hull[static_cast<std::size_t>(rng.uniform(0, static_cast<long>(n) - 1))];
    const P& b = hull[static_cast<std::size_t>(rng.uniform(0, static_cast<long>(n) - 1))];
    return {(a.x + b.x) / 2, (a.y + b.y) / 2};
  };
  Segment2<Rational>& s = c.segment;
  s.a = point();
  s.b = point();
  const long shape = rng.uniform(0, 99);
  if (shape < 10) {
    s.b = s.a;
  } else if (shape < 22) {
    if (rng.percent(50))
      s.b.x = s.a.x;
    else
      s.b.y = s.a.y;
  } else if (shape < 32) {  // on an edge's line
    static const Rational kT[] = {Rational(-1), ratio(-1, 2), Rational(0), ratio(1, 2),
                                  Rational(1),  ratio(3, 2),  Rational(2)};
    const auto i = static_cast<std::size_t>(rng.uniform(0, static_cast<long>(n) - 1));
    s.a = on_edge(i, kT[rng.uniform(0, 6)]);
    s.b = on_edge(i, kT[rng.uniform(0, 6)]);
  } else if (shape < 40) {  // through a vertex
    const P& v = hull[static_cast<std::size_t>(rng.uniform(0, static_cast<long>(n) - 1))];
    P d{Rational(rng.uniform(-3, 3)), Rational(rng.uniform(-3, 3))};
    if (sgn(d.x) == 0 && sgn(d.y) == 0) d.y = 1;
    const Rational f = small_multiplier(rng), g = small_multiplier(rng);
    s.a = {v.x + d.x * f, v.y + d.y * f};
    s.b = {v.x - d.x * g, v.y - d.y * g};
  }
  maybe_far(rng, s, 4);
  // Degenerate but valid window rings: collinear extra vertices, repeats,
  // either orientation, explicitly closed.
  std::vector<P> ring = hull;
  if (rng.percent(20)) {
    const auto i = static_cast<std::size_t>(rng.uniform(0, static_cast<long>(n) - 1));
    ring.insert(ring.begin() + static_cast<std::ptrdiff_t>(i) + 1, on_edge(i, ratio(1, 2)));
  }
  if (rng.percent(10)) {
    const auto i = static_cast<std::size_t>(rng.uniform(0, static_cast<long>(ring.size()) - 1));
    ring.insert(ring.begin() + static_cast<std::ptrdiff_t>(i), ring[i]);
  }
  if (rng.percent(50)) std::reverse(ring.begin(), ring.end());
  if (rng.percent(15)) ring.push_back(ring.front());
  const Rational f = random_scale(rng);
  if (f != 1) {
    scale(s, f);
    for (P& p : ring) {
      p.x *= f;
      p.y *= f;
    }
  }
  c.window = std::move(ring);
  if (rng.percent(50)) std::swap(s.a, s.b);
  return c;
}

HomogeneousCase random_homogeneous_case(CaseRng& rng) {
  auto hpoint = [&] {
    HPoint<Rational> h;
    for (;;) {
      const long r = rng.uniform(0, 99);
      if (r < 55)
        h.w = rng.uniform(1, 4);
      else if (r < 65)
        h.w = 0;
      else if (r < 75)
        h.w = rng.uniform(-3, -1);
      else
        h.w = ratio(rng.uniform(1, 4000), 1000);
      for (int i = 0; i < 3; ++i) {
        const long c = rng.uniform(0, 99);
        if (c < 45)
          h[i] = rng.uniform(-4, 4);
        else if (c < 70)
          h[i] = rng.percent(50) ? h.w : Rational(-h.w);  // on a clip plane
        else if (c < 80)
          h[i] = decimal(rng, 5);
        else if (c < 85)
          h[i] = fraction(rng, 5);
        else
          h[i] = 0;
      }
      if (sgn(h.x) != 0 || sgn(h.y) != 0 || sgn(h.z) != 0 || sgn(h.w) != 0) return h;
    }
  };
  HomogeneousCase c;
  HSegment<Rational>& s = c.segment;
  s.a = hpoint();
  s.b = hpoint();
  const long shape = rng.uniform(0, 99);
  if (shape < 8) {
    s.b = s.a;
  } else if (shape < 18) {  // antipodal (through the 4D origin) or same direction
    const Rational f = small_multiplier(rng) * (shape < 13 ? -1 : 1);
    for (int i = 0; i < 4; ++i) s.b[i] = s.a[i] * f;
  } else if (shape < 28) {
    s.b.w = s.a.w;
    if (sgn(s.b.x) == 0 && sgn(s.b.y) == 0 && sgn(s.b.z) == 0 && sgn(s.b.w) == 0) s.b.x = 1;
  }
  const Rational f = random_scale(rng);
  if (f != 1)
    for (int i = 0; i < 4; ++i) {
      s.a[i] *= f;
      s.b[i] *= f;
    }
  if (rng.percent(50)) std::swap(s.a, s.b);
  return c;
}

}  // namespace clipkit::cli
