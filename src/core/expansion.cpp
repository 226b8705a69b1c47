#include "clipkit/core/expansion.hpp"

namespace clipkit::fp {

Expansion diff_det_expansion(double a0, double a1, double b0, double b1, double c0, double c1,
                             double d0, double d1) {
  double ah, al, bh, bl, ch, cl, dh, dl;
  two_diff(a0, a1, ah, al);
  two_diff(b0, b1, bh, bl);
  two_diff(c0, c1, ch, cl);
  two_diff(d0, d1, dh, dl);
  Expansion e;
  e.add_product(al, bl);
  e.add_product(al, bh);
  e.add_product(ah, bl);
  e.add_product(ah, bh);
  e.add_product(-cl, dl);
  e.add_product(-cl, dh);
  e.add_product(-ch, dl);
  e.add_product(-ch, dh);
  return e;
}

int diff_det_sign_exact(double a0, double a1, double b0, double b1, double c0, double c1, double d0,
                        double d1) {
  // Second stage (collinear and near-collinear points on moderate grids, where
  // the filter cannot decide a zero): when the four differences and the two
  // products are exact, l - r is the exact determinant up to one rounding,
  // which keeps its sign (and zero).
  double ah, al, bh, bl, ch, cl, dh, dl;
  two_diff(a0, a1, ah, al);
  two_diff(b0, b1, bh, bl);
  two_diff(c0, c1, ch, cl);
  two_diff(d0, d1, dh, dl);
  if (al == 0 && bl == 0 && cl == 0 && dl == 0) {
    double l, le, r, re;
    two_product(ah, bh, l, le);
    two_product(ch, dh, r, re);
    if (le == 0 && re == 0) {
      const double det = l - r;
      return (det > 0) - (det < 0);
    }
  }
  return diff_det_expansion(a0, a1, b0, b1, c0, c1, d0, d1).sign();
}

}  // namespace clipkit::fp
