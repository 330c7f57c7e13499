// Exact rational numbers and their text forms.
//
// Rational is GMP's mpq_class: always canonical (lowest terms, positive denominator).
// Parsing reads numbers exactly as written: "0.2" is 1/5, "-3e-2" is -3/100, "1/5" is 1/5.
// The single place where exactness is given up is ToDouble() (and AlgebraicNumber::ToDouble,
// which refines and then calls it): grep for ToDouble to find every loss of exactness.
#pragma once

#include <gmpxx.h>

#include <string>
#include <string_view>

#include "base/status.h"

namespace dob {

using Rational = mpq_class;
using Integer = mpz_class;

// num/den in lowest terms. Prefer it to Rational(num, den): gmpxx's two-argument constructor
// does NOT canonicalise, and GMP's rational arithmetic assumes canonical operands.
inline Rational MakeRational(const Integer& num, const Integer& den) {
  Rational q(num, den);
  q.canonicalize();
  return q;
}

struct RationalParseLimits {
  // Largest |exponent| accepted in scientific notation ("1e400" is refused by default): the
  // exponent becomes a power of ten held exactly, so it bounds memory and time.
  int max_exponent = 400;
  // Longest text accepted, in characters (docs/api.md: expressions ≤ 10,000 characters).
  std::size_t max_length = 10000;
};

// Parses decimal ("12", "-0.25", ".5", "3e-2", "1.5E+3") or fraction ("1/5", "-2/3", "0.5/3")
// text exactly. Surrounding blanks are ignored; anything else (inner blanks, "0x10", "inf",
// "nan", "1/0", empty text) is InvalidArgument with a message that quotes the text. An exponent
// beyond limits.max_exponent or text longer than limits.max_length is LimitExceeded.
// Cost: linear in the text plus one power of ten.
StatusOr<Rational> ParseRational(std::string_view text, const RationalParseLimits& limits = {});

// The exactness boundary: the double nearest to q (ties to even), via MPFR.
double ToDouble(const Rational& q);
double ToDouble(const Integer& n);  // the nearest double, as for a Rational

// The simplest rational strictly between a and b (a < b): the one with the smallest
// denominator, and of those the smallest absolute numerator (the Stern–Brocot / continued-
// fraction choice). Used as a cheap sample point: short rationals make exact tests fast.
// Cost: one step per partial quotient of the bounds.
Rational SimplestBetween(const Rational& a, const Rational& b);

// out = x·m as an integer, for m a multiple of x's denominator (the lcm of several): num·(m/den),
// in place, without a gcd. out may not alias m.
inline void ScaleToInteger(Integer& out, const Rational& x, const Integer& m) {
  mpz_divexact(out.get_mpz_t(), m.get_mpz_t(), x.get_den_mpz_t());
  mpz_mul(out.get_mpz_t(), out.get_mpz_t(), x.get_num_mpz_t());
}

// out = a·b (out may alias neither), skipping mpq_mul's gcds when both operands are integers or
// one of them is 1: the symbolic products of the loop construction are mostly such.
inline void MultiplyInto(Rational& out, const Rational& a, const Rational& b) {
  const bool a_integer = mpz_cmp_ui(a.get_den_mpz_t(), 1) == 0, b_integer = mpz_cmp_ui(b.get_den_mpz_t(), 1) == 0;
  if (a_integer && b_integer) {
    mpz_mul(out.get_num_mpz_t(), a.get_num_mpz_t(), b.get_num_mpz_t());
    mpz_set_ui(out.get_den_mpz_t(), 1);
  } else if (a_integer && mpz_cmp_ui(a.get_num_mpz_t(), 1) == 0) {
    mpq_set(out.get_mpq_t(), b.get_mpq_t());
  } else if (b_integer && mpz_cmp_ui(b.get_num_mpz_t(), 1) == 0) {
    mpq_set(out.get_mpq_t(), a.get_mpq_t());
  } else {
    mpq_mul(out.get_mpq_t(), a.get_mpq_t(), b.get_mpq_t());
  }
}

// "p" for integers, otherwise "p/q".
std::string ToString(const Rational& q);

// Decimal text with `digits` digits after the point. kFloor/kCeil round toward -inf/+inf so
// that printed isolating intervals still enclose the value; kNearest rounds half away from 0.
enum class DecimalRounding { kNearest, kFloor, kCeil };
std::string ToDecimal(const Rational& q, int digits, DecimalRounding rounding = DecimalRounding::kNearest);

}  // namespace dob
