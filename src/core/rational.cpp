#include "clipkit/core/rational.hpp"

#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "clipkit/core/error.hpp"
#include "clipkit/core/gmp_memory.hpp"

namespace clipkit {
namespace {

[[noreturn]] void bad_number(std::string_view text, std::string_view where,
                             const std::string& why) {
  std::string msg;
  if (!where.empty()) {
    msg.append(where);
    msg.append(": ");
  }
  msg.append("invalid number '");
  msg.append(excerpt(text));
  msg.append("': ");
  msg.append(why);
  throw InvalidInput(msg);
}

void check_digit_count(std::string_view text, std::string_view where, std::size_t digits,
                       const char* what) {
  if (digits > kMaxNumberDigits)
    bad_number(text, where,
               std::string(what) + " has " + std::to_string(digits) + " digits, above the limit " +
                   std::to_string(kMaxNumberDigits));
}

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

mpz_class pow10(unsigned long e) {
  mpz_class r;
  mpz_ui_pow_ui(r.get_mpz_t(), 10, e);
  return r;
}

}  // namespace

bool parse_short_decimal(std::string_view text, Rational& out) {
  // [+-]digits[.digits], at most 19 digits: the value is m / 10^k with m and
  // 10^k in 64 bits. The common factors (only 2s and 5s can be common) come
  // out by shifts and divisions by 5, so m / den is in lowest terms without
  // a gcd.
  std::size_t i = 0;
  const bool negative = !text.empty() && text[0] == '-';
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) i = 1;
  std::uint64_t m = 0;
  int digits = 0, k = 0;
  bool dot = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      if (++digits > 19) return false;
      m = m * 10 + static_cast<std::uint64_t>(c - '0');
      k += dot;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      return false;  // an exponent, p/q or anything else: the general parser
    }
  }
  if (digits == 0) return false;
  if (m == 0) {
    out = 0;
    return true;
  }
  int twos = k, fives = k;  // den = 2^twos 5^fives
  const int z = std::countr_zero(m);
  const int a = z < twos ? z : twos;
  m >>= a;
  twos -= a;
  while (fives > 0 && m % 5 == 0) {
    m /= 5;
    --fives;
  }
  std::uint64_t den = std::uint64_t(1) << twos;
  for (int f = 0; f < fives; ++f) den *= 5;
  static_assert(sizeof(unsigned long) == 8, "mpq_set_ui takes 64-bit values here");
  mpq_set_ui(out.get_mpq_t(), static_cast<unsigned long>(m), static_cast<unsigned long>(den));
  if (negative) mpq_neg(out.get_mpq_t(), out.get_mpq_t());
  gmp_memory::check();  // GMP ran out of memory: std::bad_alloc
  return true;
}

Rational parse_rational(std::string_view text, std::string_view where) {
  if (Rational r; parse_short_decimal(text, r)) return r;
  std::string_view s = text;
  if (s.empty()) bad_number(text, where, "empty");
  bool negative = false;
  if (s.front() == '+' || s.front() == '-') {
    negative = s.front() == '-';
    s.remove_prefix(1);
  }
  if (auto slash = s.find('/'); slash != std::string_view::npos) {
    std::string_view p = s.substr(0, slash), q = s.substr(slash + 1);
    if (!all_digits(p) || !all_digits(q))
      bad_number(text, where, "expected p/q with decimal digits");
    check_digit_count(text, where, p.size(), "the numerator p");
    check_digit_count(text, where, q.size(), "the denominator q");
    mpz_class num(std::string(p), 10), den(std::string(q), 10);
    if (den == 0) bad_number(text, where, "zero denominator");
    Rational r(num, den);
    r.canonicalize();
    gmp_memory::check();  // GMP ran out of memory building it: std::bad_alloc
    return negative ? Rational(-r) : r;
  }
  std::string_view mant = s, expo;
  if (auto e = s.find_first_of("eE"); e != std::string_view::npos) {
    mant = s.substr(0, e);
    expo = s.substr(e + 1);
    if (expo.empty()) bad_number(text, where, "missing exponent digits");
  }
  std::string_view ip = mant, fp;
  if (auto dot = mant.find('.'); dot != std::string_view::npos) {
    ip = mant.substr(0, dot);
    fp = mant.substr(dot + 1);
  }
  if (ip.empty() && fp.empty()) bad_number(text, where, "no digits");
  if ((!ip.empty() && !all_digits(ip)) || (!fp.empty() && !all_digits(fp)))
    bad_number(text, where, "expected a decimal number such as -1.25e3 or a rational p/q");
  check_digit_count(text, where, ip.size() + fp.size(), "the decimal");
  long exp10 = 0;
  if (!expo.empty()) {
    bool eneg = false;
    std::string_view ed = expo;
    if (ed.front() == '+' || ed.front() == '-') {
      eneg = ed.front() == '-';
      ed.remove_prefix(1);
    }
    if (!all_digits(ed)) bad_number(text, where, "malformed exponent");
    while (ed.size() > 1 && ed.front() == '0') ed.remove_prefix(1);
    long v = 0;
    if (ed.size() <= 6) std::from_chars(ed.data(), ed.data() + ed.size(), v);
    if (ed.size() > 6 || v > kMaxDecimalExponent)
      bad_number(text, where,
                 "exponent " + std::string(eneg ? "-" : "") + excerpt(ed, 12) +
                     " is outside the limit [-" + std::to_string(kMaxDecimalExponent) + ", " +
                     std::to_string(kMaxDecimalExponent) + "]");
    exp10 = eneg ? -v : v;
  }
  std::string digits(ip);
  digits.append(fp);
  exp10 -= static_cast<long>(fp.size());
  mpz_class num(digits.empty() ? std::string("0") : digits, 10);
  Rational r;
  if (exp10 >= 0) {
    r = Rational(num * pow10(static_cast<unsigned long>(exp10)));
  } else {
    r = Rational(num, pow10(static_cast<unsigned long>(-exp10)));
    r.canonicalize();
  }
  gmp_memory::check();  // GMP ran out of memory building it: std::bad_alloc
  return negative ? Rational(-r) : r;
}

std::string to_string(const Rational& v) {
  if (v.get_den() == 1) return v.get_num().get_str();
  return v.get_num().get_str() + "/" + v.get_den().get_str();
}

std::string format_double(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

namespace {

// |v| (nonzero) as d.ddddddddddddddddeE: 17 significant digits, the nearest
// (ties away from zero), or the exact p/q when |E| > kMaxDecimalExponent.
std::string scientific_or_exact(const Rational& v) {
  const mpz_class num = abs(v.get_num()), den = v.get_den();
  // e = floor(log10 |v|): the digit counts give it within one; adjust.
  long e = static_cast<long>(mpz_sizeinbase(num.get_mpz_t(), 10)) -
           static_cast<long>(mpz_sizeinbase(den.get_mpz_t(), 10));
  auto at_least_pow10 = [&](long k) {  // |v| >= 10^k
    return k >= 0 ? num >= den * pow10(static_cast<unsigned long>(k))
                  : num * pow10(static_cast<unsigned long>(-k)) >= den;
  };
  while (!at_least_pow10(e)) --e;
  while (at_least_pow10(e + 1)) ++e;
  if (e > kMaxDecimalExponent || e < -kMaxDecimalExponent) return to_string(v);
  // q = round(|v| 10^(16 - e)), in [10^16, 10^17].
  const long shift = 16 - e;
  mpz_class n = num, d = den;
  if (shift >= 0)
    n *= pow10(static_cast<unsigned long>(shift));
  else
    d *= pow10(static_cast<unsigned long>(-shift));
  mpz_class q = (2 * n + d) / (2 * d);
  if (q == pow10(17)) {
    q = pow10(16);
    ++e;
  }
  std::string digits = q.get_str();
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  std::string out = sgn(v) < 0 ? "-" : "";
  out += digits[0];
  if (digits.size() > 1) out += "." + digits.substr(1);
  return out + "e" + std::to_string(e);
}

}  // namespace

std::string to_decimal_string(const Rational& v) {
  if (v.get_den() == 1) return v.get_num().get_str();
  // A terminating decimal is printed exactly; otherwise the nearest double.
  mpz_class d = v.get_den();
  unsigned long twos = mpz_remove(d.get_mpz_t(), d.get_mpz_t(), mpz_class(2).get_mpz_t());
  unsigned long fives = mpz_remove(d.get_mpz_t(), d.get_mpz_t(), mpz_class(5).get_mpz_t());
  if (d == 1 && twos + fives < 400) {
    unsigned long k = std::max(twos, fives);
    mpz_class scaled = v.get_num() * pow10(k) / v.get_den();  // exact
    bool neg = scaled < 0;
    const std::string digits = mpz_class(abs(scaled)).get_str();
    // digits = integer part followed by exactly k fraction digits (left-padded).
    std::string s;
    if (digits.size() <= k) {
      s = "0.";
      s.append(k - digits.size(), '0');
      s += digits;
    } else {
      s = digits.substr(0, digits.size() - k);
      s += '.';
      s += digits.substr(digits.size() - k);
    }
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return neg ? "-" + s : s;
  }
  const double nearest = round_to_double(v);
  // Within the normal double range the nearest double's shortest decimal
  // reads back as that double. Outside it (inf, 0 or a subnormal for a value
  // that is not), 17 significant digits, rounded exactly; beyond the exponent
  // the reader takes, the exact p/q.
  if (std::isfinite(nearest) && std::fabs(nearest) >= std::numeric_limits<double>::min())
    return format_double(nearest);
  return scientific_or_exact(v);
}

Rational rational_from_double(double v) {
  if (!std::isfinite(v)) throw InvalidInput("value " + format_double(v) + " is not finite");
  Rational r;
  mpq_set_d(r.get_mpq_t(), v);  // exact for finite doubles
  return r;
}

double round_to_double(const Rational& v) {
  const int sign = sgn(v);
  if (sign == 0) return 0.0;
  mpz_class a = abs(v.get_num());
  const mpz_class& b = v.get_den();
  // a/b lies in [2^(e-1), 2^(e+1)); scale so the integer quotient has 55..57 bits.
  const long e = static_cast<long>(mpz_sizeinbase(a.get_mpz_t(), 2)) -
                 static_cast<long>(mpz_sizeinbase(b.get_mpz_t(), 2));
  const long shift = 56 - e;  // value = q * 2^-shift (+ remainder)
  mpz_class num = a, den = b;
  if (shift >= 0)
    num <<= static_cast<mp_bitcnt_t>(shift);
  else
    den <<= static_cast<mp_bitcnt_t>(-shift);
  mpz_class q, r;
  mpz_tdiv_qr(q.get_mpz_t(), r.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  const bool sticky = r != 0;
  const long bits = static_cast<long>(mpz_sizeinbase(q.get_mpz_t(), 2));
  // Exponent of the value's leading bit, and of the last kept bit.
  const long lead = bits - 1 - shift;
  if (lead > 1023) return sign * std::numeric_limits<double>::infinity();
  long lsb = lead - 52;
  if (lsb < -1074) lsb = -1074;   // gradual underflow keeps fewer bits
  const long drop = lsb + shift;  // bits of q below the last kept bit
  mpz_class m;
  if (drop <= 0) {
    m = q << static_cast<mp_bitcnt_t>(-drop);  // cannot happen with sticky set
  } else {
    m = q >> static_cast<mp_bitcnt_t>(drop);
    mpz_class rest = q - (m << static_cast<mp_bitcnt_t>(drop));
    mpz_class half = mpz_class(1) << static_cast<mp_bitcnt_t>(drop - 1);
    if (rest > half || (rest == half && (sticky || mpz_odd_p(m.get_mpz_t())))) m += 1;
  }
  // m has at most 54 bits, so the conversion is exact; ldexp is exact or overflows.
  const double mant = m.get_d();
  double out = std::ldexp(mant, static_cast<int>(lsb));
  return sign < 0 ? -out : out;
}

mpz_class round_to_grid_mpz(const Rational& v, int frac_bits) {
  mpz_class num = v.get_num(), den = v.get_den();
  if (frac_bits >= 0)
    num <<= static_cast<mp_bitcnt_t>(frac_bits);
  else
    den <<= static_cast<mp_bitcnt_t>(-frac_bits);
  mpz_class q, r;
  mpz_fdiv_qr(q.get_mpz_t(), r.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  const int c = cmp(mpz_class(2 * r), den);
  if (c > 0 || (c == 0 && mpz_odd_p(q.get_mpz_t()))) q += 1;
  return q;
}

}  // namespace clipkit
