// Shared by the oracle translation units (internal, not installed): CGAL's
// exact rational kernel and conversions between clipkit's and CGAL's
// rationals and points.
#pragma once

#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <gmpxx.h>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"

#include <type_traits>

namespace clipkit::oracle::cgal {

using Q = CGAL::Gmpq;
using EK = CGAL::Simple_cartesian<Q>;
using P2 = EK::Point_2;

inline Q to_q(const Rational& r) {
  return Q(r.get_mpq_t());
}
inline Rational from_q(const Q& q) {
  Rational r;
  mpq_set(r.get_mpq_t(), q.mpq());
  return r;
}
inline P2 to_p(const Point2<Rational>& p) {
  return P2(to_q(p.x), to_q(p.y));
}
inline Point2<Rational> from_p(const P2& p) {
  return {from_q(p.x()), from_q(p.y())};
}

// Conversions between clipkit's rationals (mpq_class) and a kernel's exact
// number type ET, which is mpq_class when CGAL is configured with gmpxx
// (CGAL_USE_GMPXX) and Gmpq otherwise. Templates, so that only the branch for
// the actual ET is instantiated.
template <class T>
T to_exact(const Rational& r) {
  if constexpr (std::is_same_v<T, mpq_class>)
    return r;
  else
    return T(r.get_mpq_t());
}

template <class T>
Rational from_exact(const T& q) {
  if constexpr (std::is_same_v<T, mpq_class>) {
    return q;
  } else {
    Rational r;
    mpq_set(r.get_mpq_t(), q.mpq());
    return r;
  }
}

}  // namespace clipkit::oracle::cgal
