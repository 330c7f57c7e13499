#include "polynomial/rational.h"

#include <cassert>

#include <mpfr.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace dob {
namespace {

std::string Quote(std::string_view text) {
  std::string shown(text.substr(0, 40));
  if (text.size() > 40) shown += "...";
  return "\"" + shown + "\"";
}

// Parses an unsigned-or-signed decimal with optional exponent. `text` is already trimmed.
StatusOr<Rational> ParseDecimal(std::string_view text, std::string_view whole,
                                const RationalParseLimits& limits) {
  // Built only for an error (this runs for every number of every request).
  static constexpr const char* expected =
      " is not a number: expected a decimal such as 12, -0.25 or 3e-2, or a fraction such as 1/5";
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  std::string digits;
  long fraction_digits = 0;
  bool any_digit = false;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
    digits += text[i++];
    any_digit = true;
  }
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
      digits += text[i++];
      ++fraction_digits;
      any_digit = true;
    }
  }
  if (!any_digit) return InvalidArgument(Quote(whole) + expected);
  long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) exp_negative = text[i++] == '-';
    if (i >= text.size()) return InvalidArgument(Quote(whole) + expected);
    long value = 0;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
      value = value * 10 + (text[i++] - '0');
      if (value > limits.max_exponent) {
        return LimitExceeded(Quote(whole) + " has an exponent beyond the limit of ±" +
                             std::to_string(limits.max_exponent));
      }
    }
    exponent = exp_negative ? -value : value;
  }
  if (i != text.size()) return InvalidArgument(Quote(whole) + expected);
  exponent -= fraction_digits;
  if (exponent > limits.max_exponent || exponent < -limits.max_exponent - static_cast<long>(limits.max_length)) {
    return LimitExceeded(Quote(whole) + " has an exponent beyond the limit of ±" +
                         std::to_string(limits.max_exponent));
  }
  Rational result;
  if (digits.size() <= 18 && exponent >= -18 && exponent <= 0) {
    // The usual short decimal ("146.44"): mantissa and power of ten in machine words.
    unsigned long mantissa = 0, power = 1;
    for (char d : digits) mantissa = mantissa * 10 + static_cast<unsigned long>(d - '0');
    for (long k = 0; k < -exponent; ++k) power *= 10;
    mpz_set_ui(result.get_num_mpz_t(), mantissa);
    mpz_set_ui(result.get_den_mpz_t(), power);
  } else {
    Integer mantissa(digits.empty() ? "0" : digits, 10);
    Integer power;
    mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
    result = exponent >= 0 ? Rational(mantissa * power) : Rational(mantissa, power);
  }
  result.canonicalize();
  if (negative) mpq_neg(result.get_mpq_t(), result.get_mpq_t());
  return result;
}

}  // namespace

StatusOr<Rational> ParseRational(std::string_view text, const RationalParseLimits& limits) {
  if (text.size() > limits.max_length) {
    return LimitExceeded("number text of " + std::to_string(text.size()) +
                         " characters exceeds the limit of " + std::to_string(limits.max_length));
  }
  std::string_view whole = text;
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  if (text.empty()) return InvalidArgument("empty text is not a number");
  std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) return ParseDecimal(text, whole, limits);
  DOB_ASSIGN_OR_RETURN(Rational numerator, ParseDecimal(text.substr(0, slash), whole, limits));
  std::string_view denominator_text = text.substr(slash + 1);
  if (!denominator_text.empty() && (denominator_text[0] == '+' || denominator_text[0] == '-')) {
    return InvalidArgument(Quote(whole) + ": put the sign on the numerator of a fraction");
  }
  DOB_ASSIGN_OR_RETURN(Rational denominator, ParseDecimal(denominator_text, whole, limits));
  if (denominator == 0) return InvalidArgument(Quote(whole) + " divides by zero");
  return Rational(numerator / denominator);
}

namespace {

// The nearest double to what `set` puts into a 53-bit MPFR number (rounding to nearest once).
template <class Set>
double NearestDouble(const Set& set) {
  mpfr_t x;
  mpfr_init2(x, 53);
  set(x);
  const double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return d;
}

}  // namespace

double ToDouble(const Rational& q) {
  // Numerator and denominator below 2^53 are exact doubles, and IEEE division rounds their
  // quotient to nearest (ties to even), as MPFR would.
  constexpr long kExact = 1L << 53;
  const mpz_srcptr num = q.get_num_mpz_t(), den = q.get_den_mpz_t();
  if (mpz_fits_slong_p(num) && mpz_fits_slong_p(den)) {
    const long n = mpz_get_si(num), d = mpz_get_si(den);
    if (n > -kExact && n < kExact && d < kExact) return static_cast<double>(n) / static_cast<double>(d);
  }
  return NearestDouble([&](mpfr_t x) { mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN); });
}

double ToDouble(const Integer& n) {
  if (n.fits_slong_p() && std::abs(n.get_si()) < (1L << 53)) return static_cast<double>(n.get_si());  // exact
  return NearestDouble([&](mpfr_t x) { mpfr_set_z(x, n.get_mpz_t(), MPFR_RNDN); });
}

std::string ToString(const Rational& q) {
  // Most coefficients are machine-word fractions: printed with to_chars, without GMP's size
  // estimate, allocation and base conversion per part (a sixtieth of a request's time, before).
  if (mpz_fits_slong_p(q.get_num_mpz_t()) && mpz_fits_slong_p(q.get_den_mpz_t())) {
    char buffer[48];  // "-9223372036854775808/9223372036854775807"
    char* end = std::to_chars(buffer, buffer + sizeof buffer, mpz_get_si(q.get_num_mpz_t())).ptr;
    const long den = mpz_get_si(q.get_den_mpz_t());
    if (den != 1) {
      *end++ = '/';
      end = std::to_chars(end, buffer + sizeof buffer, den).ptr;
    }
    return std::string(buffer, end);
  }
  return q.get_str(10);
}

namespace {

// 10^k, from a table for the digit counts the encoders use (read-only once built: thread-safe).
void MultiplyByPowerOfTen(Integer& out, const Integer& n, int k) {
  constexpr int kTabled = 64;
  static const std::vector<Integer> powers = [] {
    std::vector<Integer> p(kTabled + 1);
    p[0] = 1;
    for (int i = 1; i <= kTabled; ++i) p[static_cast<std::size_t>(i)] = p[static_cast<std::size_t>(i - 1)] * 10;
    return p;
  }();
  if (k <= kTabled) {
    mpz_mul(out.get_mpz_t(), n.get_mpz_t(), powers[static_cast<std::size_t>(k)].get_mpz_t());
    return;
  }
  mpz_ui_pow_ui(out.get_mpz_t(), 10, static_cast<unsigned long>(k));
  out *= n;
}

}  // namespace

std::string ToDecimal(const Rational& q, int digits, DecimalRounding rounding) {
  // q·10^digits = num·10^digits / den, rounded in integers (no gcd: q is in lowest terms, den > 0).
  Integer scaled;
  MultiplyByPowerOfTen(scaled, q.get_num(), digits);
  const Integer& den = q.get_den();
  Integer n;
  switch (rounding) {
    case DecimalRounding::kFloor:
      mpz_fdiv_q(n.get_mpz_t(), scaled.get_mpz_t(), den.get_mpz_t());
      break;
    case DecimalRounding::kCeil:
      mpz_cdiv_q(n.get_mpz_t(), scaled.get_mpz_t(), den.get_mpz_t());
      break;
    case DecimalRounding::kNearest: {  // floor(|x| + 1/2) = floor((2|num·10^d| + den) / (2·den)), signed back
      Integer twice = abs(scaled);
      mpz_mul_2exp(twice.get_mpz_t(), twice.get_mpz_t(), 1);
      twice += den;
      Integer twice_den = den;
      mpz_mul_2exp(twice_den.get_mpz_t(), twice_den.get_mpz_t(), 1);
      mpz_fdiv_q(n.get_mpz_t(), twice.get_mpz_t(), twice_den.get_mpz_t());
      if (scaled < 0) n = -n;
      break;
    }
  }
  // |n|'s digits, at least digits + 1 of them (leading zeros), then the point put in: one string.
  const bool negative = sgn(n) < 0;
  mpz_abs(n.get_mpz_t(), n.get_mpz_t());
  const std::size_t width = mpz_sizeinbase(n.get_mpz_t(), 10);  // exact, or one too many
  std::string text(width + 1, '\0');
  mpz_get_str(text.data(), 10, n.get_mpz_t());
  text.resize(std::strlen(text.c_str()));
  const auto places = static_cast<std::size_t>(std::max(digits, 0));
  if (digits > 0 && text.size() <= places) text.insert(0, places + 1 - text.size(), '0');
  std::string out;
  out.reserve(text.size() + 2);
  if (negative) out.push_back('-');
  out.append(text, 0, text.size() - places);
  if (digits > 0) {
    out.push_back('.');
    out.append(text, text.size() - places, places);
  }
  return out;
}

Rational SimplestBetween(const Rational& a, const Rational& b) {
  assert(a < b);
  if (a < 0 && b > 0) return 0;
  if (b <= 0) return -SimplestBetween(-b, -a);
  // 0 <= a < b. The smallest integer above a, if it is below b; else, with f = floor(a),
  // x ∈ (a, b) iff 1/(x − f) ∈ (1/(b − f), 1/(a − f)), an interval above 1.
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), a.get_num_mpz_t(), a.get_den_mpz_t());
  if (Rational(f + 1) < b) return Rational(f + 1);
  const Rational low = 1 / (b - f);
  if (a == f) {  // (low, ∞): the smallest integer above low
    Integer g;
    mpz_fdiv_q(g.get_mpz_t(), low.get_num_mpz_t(), low.get_den_mpz_t());
    return f + 1 / Rational(g + 1);
  }
  return f + 1 / SimplestBetween(low, 1 / (a - f));
}

}  // namespace dob
