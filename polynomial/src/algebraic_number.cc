#include "polynomial/algebraic_number.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>

namespace dob {

AlgebraicNumber::AlgebraicNumber(const Rational& value) : lower_(value), upper_(value) {
  // q·x − p for value = p/q in lowest terms (q > 0): primitive already, no gcds.
  integer_coefficients_.reserve(2);
  integer_coefficients_.push_back(-value.get_num());
  integer_coefficients_.push_back(value.get_den());
  polynomial_ = FromIntegerCoefficients(integer_coefficients_);
}

AlgebraicNumber::AlgebraicNumber(Polynomial polynomial, Rational lower, Rational upper)
    : polynomial_(std::move(polynomial)), lower_(std::move(lower)), upper_(std::move(upper)) {
  if (lower_ == upper_) {
    polynomial_ = PrimitivePart(Polynomial(std::vector<Rational>{-lower_, 1}));
    return;
  }
  polynomial_ = PrimitivePart(polynomial_);
  integer_coefficients_ = PrimitiveIntegerCoefficients(polynomial_);
  sign_at_lower_ = SignAt(lower_);
  assert(lower_ < upper_ && sign_at_lower_ != 0 && SignAt(upper_) == -sign_at_lower_);
}

AlgebraicNumber AlgebraicNumber::FromIntegerPolynomial(std::vector<Integer> a, Rational lower, Rational upper) {
  assert(a.size() >= 2 && a.back() != 0 && lower < upper);
  Integer content = 0;
  for (const auto& c : a) mpz_gcd(content.get_mpz_t(), content.get_mpz_t(), c.get_mpz_t());
  if (a.back() < 0) content = -content;
  if (content != 1) {
    for (auto& c : a) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), content.get_mpz_t());
  }
  AlgebraicNumber x;
  x.integer_coefficients_ = std::move(a);
  x.lower_ = std::move(lower);
  x.upper_ = std::move(upper);
  x.sign_at_lower_ = x.SignAt(x.lower_);
  if (x.sign_at_lower_ == 0) return AlgebraicNumber(x.lower_);
  if (x.SignAt(x.upper_) == 0) return AlgebraicNumber(x.upper_);
  assert(x.SignAt(x.upper_) == -x.sign_at_lower_);
  x.polynomial_ = FromIntegerCoefficients(x.integer_coefficients_);
  return x;
}

int AlgebraicNumber::SignAt(const Rational& x) const {
  return sgn(HomogeneousValue(integer_coefficients_, x.get_num(), x.get_den()));
}


namespace {

// Bits b with 2^-b <= w (w > 0).
long BitsFor(const Rational& w) {
  long bits = static_cast<long>(mpz_sizeinbase(w.get_den_mpz_t(), 2)) - static_cast<long>(mpz_sizeinbase(w.get_num_mpz_t(), 2)) + 1;
  return std::max(bits, 1L);
}

}  // namespace

namespace {

// A start for Newton's method: safeguarded Newton in long double from the midpoint, or nullopt
// when it overflows or does not converge. Only a starting point: the exact iterations and
// the certificate below decide, so a poor start costs time, never correctness.
std::optional<Rational> FloatingStart(const std::vector<Integer>& a, const Rational& lower, const Rational& upper) {
  // Coefficients below 2^63 are exact in long double (64-bit significand), so that the estimate
  // is good to about 2^-60 and one exact Newton step then reaches 1e-32; larger ones go
  // through double.
  std::vector<long double> c;
  c.reserve(a.size());
  for (const auto& x : a) {
    const long double d = x.fits_slong_p() ? static_cast<long double>(x.get_si()) : static_cast<long double>(ToDouble(x));
    if (!std::isfinite(d)) return std::nullopt;
    c.push_back(d);
  }
  // Safeguarded Newton: a floating bracket [left, right] around the sign change shrinks with every
  // iterate, and a step that would leave it bisects instead — so wide intervals (the one-root
  // shortcut's (0, bound)) converge too. Floating signs may be wrong near the root; the exact
  // certificate decides afterwards.
  const auto value = [&c](long double x, long double* derivative) {
    long double v = c.back(), dv = 0;
    for (std::size_t i = c.size() - 1; i-- > 0;) {
      dv = dv * x + v;
      v = v * x + c[i];
    }
    *derivative = dv;
    return v;
  };
  long double left = mpq_get_d(lower.get_mpq_t()), right = mpq_get_d(upper.get_mpq_t()), unused = 0;
  const bool negative_at_a = value(left, &unused) < 0;
  long double x = (left + right) / 2;
  for (int iteration = 0; iteration < 200; ++iteration) {
    long double dv = 0;
    const long double v = value(x, &dv);
    if (!std::isfinite(v) || !std::isfinite(dv)) return std::nullopt;
    if ((v < 0) == negative_at_a) {
      left = x;
    } else {
      right = x;
    }
    long double next = dv != 0 ? x - v / dv : (left + right) / 2;
    if (!(next > left && next < right)) next = (left + right) / 2;
    const bool done = v == 0 || std::abs(next - x) <= 1e-18L * std::abs(next);
    x = next;
    if (done) {
      // x exactly, as a dyadic rational: 63 bits of its significand times a power of two.
      int exponent = 0;
      const long double fraction = std::frexp(x, &exponent);  // x = fraction·2^exponent
      Rational r(static_cast<long>(std::ldexp(fraction, 63)));
      exponent -= 63;
      if (exponent >= 0) {
        mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(exponent));
      } else {
        mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-exponent));
      }
      return r;
    }
  }
  return std::nullopt;
}

// floor(v·2^bits)/2^bits for v = n/d (d ≠ 0), in lowest terms without a general gcd: keeps
// Newton's iterates small.
Rational DyadicFloor(Integer n, Integer d, long bits) {
  if (sgn(d) < 0) {
    n = -n;
    d = -d;
  }
  mpz_mul_2exp(n.get_mpz_t(), n.get_mpz_t(), static_cast<mp_bitcnt_t>(bits));
  Rational r;
  mpz_fdiv_q(mpq_numref(r.get_mpq_t()), n.get_mpz_t(), d.get_mpz_t());
  mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(bits));  // strips common twos: no gcd
  return r;
}

// x + direction·2^-j (direction ±1) for a dyadic x (its denominator a power of two), in lowest
// terms by shifts and one integer addition — no gcd; other x by rational arithmetic.
Rational DyadicOffset(const Rational& x, long j, int direction) {
  const mpz_srcptr den = x.get_den_mpz_t();
  const long e = static_cast<long>(mpz_sizeinbase(den, 2)) - 1;
  if (static_cast<long>(mpz_scan1(den, 0)) != e) {  // not a power of two (Newton's iterates always are)
    Rational step(1);
    mpq_div_2exp(step.get_mpq_t(), step.get_mpq_t(), static_cast<mp_bitcnt_t>(j));
    return direction > 0 ? Rational(x + step) : Rational(x - step);
  }
  const long b = std::max(e, j);  // both over 2^b
  Integer n, unit(1);
  mpz_mul_2exp(n.get_mpz_t(), x.get_num_mpz_t(), static_cast<mp_bitcnt_t>(b - e));
  mpz_mul_2exp(unit.get_mpz_t(), unit.get_mpz_t(), static_cast<mp_bitcnt_t>(b - j));
  if (direction > 0) {
    n += unit;
  } else {
    n -= unit;
  }
  Rational r;
  mpq_set_z(r.get_mpq_t(), n.get_mpz_t());
  mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(b));  // strips common twos: no gcd
  return r;
}

}  // namespace

bool AlgebraicNumber::TryNewton(const Rational& width, const Deadline& deadline) {
  // Newton's method on dyadic iterates, from a long-double estimate when there is one (two exact
  // steps then reach 1e-32) else from the midpoint, then an exact certificate: the new interval
  // is accepted only if the defining polynomial changes sign across it (it lies inside the
  // isolating interval, so it then isolates the same root).
  const Rational target = width / 4;
  const double target_hint = mpq_get_d(target.get_mpq_t());
  const long bits = BitsFor(target) + 8;
  // The certificate: x ± 2^-j (dyadic, 2^-j <= target, so the result is at most width/2 wide)
  // inside the isolating interval, with the sign change of the root there.
  const long step_bits = BitsFor(target);  // the step is 2^-step_bits
  const auto certify = [&](const Rational& centre) {
    Rational a = DyadicOffset(centre, step_bits, -1), b = DyadicOffset(centre, step_bits, +1);
    if (a < lower_) a = lower_;
    if (b > upper_) b = upper_;
    const int sa = SignAt(a), sb = SignAt(b);
    if (sa == 0 || sb == 0) {
      *this = AlgebraicNumber(sa == 0 ? a : b);
      return true;
    }
    if (sa != sign_at_lower_ || sb != -sign_at_lower_) return false;
    lower_ = std::move(a);
    upper_ = std::move(b);
    return true;
  };
  const std::optional<Rational> start = FloatingStart(integer_coefficients_, lower_, upper_);
  if (start && sgn(*start) != 0) {
    // A converged long-double Newton estimate of a simple root is within a few units of 2^-53
    // (relative) of it: when the width asked for is coarser than about 2^-48
    // (relative), the bracket is tried around it at once — two exact signs, no exact Newton step.
    int exponent = 0;
    std::frexp(mpq_get_d(start->get_mpq_t()), &exponent);  // |start| < 2^exponent (about)
    if (BitsFor(target) <= 50 - exponent && certify(*start)) return true;
  }
  const std::vector<Integer> derivative = IntegerDerivative(integer_coefficients_);
  Rational x = start.value_or((lower_ + upper_) / 2);
  if (x < lower_ || x > upper_) x = (lower_ + upper_) / 2;
  for (int iteration = 0; iteration < 10; ++iteration) {
    if (deadline.expired()) return false;  // two evaluations per step: milliseconds at high degree
    // x − p(x)/p'(x) = (p·M − N)/(q·M) with N = q^n·p(x), M = q^(n−1)·p'(x), x = p/q.
    Integer m = HomogeneousValue(derivative, x.get_num(), x.get_den());
    if (m == 0) return false;
    const Integer n = HomogeneousValue(integer_coefficients_, x.get_num(), x.get_den());
    Rational next = DyadicFloor(x.get_num() * m - n, x.get_den() * m, bits);
    if (next < lower_ || next > upper_) return false;
    const Rational change = abs(next - x);
    x = std::move(next);
    if (change <= target) return certify(x);
    // Quadratic convergence: x is off by about C·change² with C ~ |p''/2p'| ~ degree/|x|. Far
    // below the target (a margin of 16, estimated in doubles: only a hint), the certificate
    // is tried at once, saving the step that would only confirm it; when it fails the
    // iteration goes on.
    const double c = mpq_get_d(change.get_mpq_t()), at = std::abs(mpq_get_d(x.get_mpq_t()));
    if (c * c * 16 <= target_hint * std::max(1.0, at) && certify(x)) return true;
  }
  return false;
}

Status AlgebraicNumber::RefineToWidth(const Rational& width, const Deadline& deadline) {
  assert(width > 0);
  // Bisect a few times until Newton's method takes over (quadratic convergence, certified).
  while (!is_rational() && upper_ - lower_ > width) {
    DOB_RETURN_IF_ERROR(deadline.Check("the refinement of an algebraic number"));
    if (TryNewton(width, deadline)) return Status::Ok();
    for (int halving = 0; halving < 6 && upper_ - lower_ > width; ++halving) {
      DOB_RETURN_IF_ERROR(deadline.Check("the refinement of an algebraic number"));
      Rational middle = (lower_ + upper_) / 2;
      int s = SignAt(middle);
      if (s == 0) {
        *this = AlgebraicNumber(middle);
        return Status::Ok();
      }
      if (s == sign_at_lower_) {
        lower_ = std::move(middle);
      } else {
        upper_ = std::move(middle);
      }
    }
  }
  return Status::Ok();
}

void AlgebraicNumber::RecogniseRational() {
  if (is_rational()) return;
  const Integer& lead = integer_coefficients_.back();
  Rational scaled = (lower_ + upper_) / 2 * lead;
  Integer nearest;
  mpz_fdiv_q(nearest.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  if (scaled - nearest >= Rational(1, 2)) nearest += 1;
  const Rational candidate = MakeRational(nearest, lead);
  if (candidate > lower_ && candidate < upper_ && SignAt(candidate) == 0) *this = AlgebraicNumber(candidate);
}

double AlgebraicNumber::ToDouble() const {
  if (is_rational()) return dob::ToDouble(lower_);
  // Already narrow enough (an interval away from 0, relative width ≤ 2^-70, well inside one
  // double ulp): no copy, no refinement — the response encoder asks after refining to 1e-32.
  if (sgn(lower_) == sgn(upper_) && sgn(lower_) != 0) {
    Rational width = abs(lower_) < abs(upper_) ? abs(lower_) : abs(upper_);
    mpz_mul_2exp(width.get_den_mpz_t(), width.get_den_mpz_t(), 70);
    width.canonicalize();
    if (upper_ - lower_ <= width) return dob::ToDouble((lower_ + upper_) / 2);
  }
  AlgebraicNumber copy = *this;
  // Zero is never an irrational root, so halving eventually leaves it outside the interval.
  while (!copy.is_rational() && copy.lower_ <= 0 && copy.upper_ >= 0) {
    copy.RefineToWidth((copy.upper_ - copy.lower_) / 2);
  }
  if (!copy.is_rational()) {
    // Relative width 2^-70 is well inside one double ulp (2^-52 relative).
    Rational width = abs(copy.lower_);
    if (abs(copy.upper_) < width) width = abs(copy.upper_);
    mpz_mul_2exp(width.get_den_mpz_t(), width.get_den_mpz_t(), 70);
    width.canonicalize();
    copy.RefineToWidth(width);
  }
  return dob::ToDouble((copy.lower_ + copy.upper_) / 2);
}

std::string AlgebraicNumber::ToDecimal(int digits) const {
  if (is_rational()) return dob::ToDecimal(lower_, digits);
  Integer scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(digits + 1));
  const Rational width(Integer(1), scale);
  if (upper_ - lower_ <= width) return dob::ToDecimal((lower_ + upper_) / 2, digits);  // narrow already
  AlgebraicNumber copy = *this;
  copy.RefineToWidth(width);
  return dob::ToDecimal((copy.lower_ + copy.upper_) / 2, digits);
}

std::pair<std::string, std::string> AlgebraicNumber::DecimalInterval(int digits) const {
  if (is_rational()) {
    return {dob::ToDecimal(lower_, digits, DecimalRounding::kFloor), dob::ToDecimal(lower_, digits, DecimalRounding::kCeil)};
  }
  Integer scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  const Rational width(Integer(1), scale);
  if (upper_ - lower_ <= width) {  // narrow already
    return {dob::ToDecimal(lower_, digits, DecimalRounding::kFloor), dob::ToDecimal(upper_, digits, DecimalRounding::kCeil)};
  }
  AlgebraicNumber copy = *this;
  copy.RefineToWidth(width);
  return {dob::ToDecimal(copy.lower_, digits, DecimalRounding::kFloor),
          dob::ToDecimal(copy.upper_, digits, DecimalRounding::kCeil)};
}

}  // namespace dob
