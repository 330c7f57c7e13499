// Exact parsing and the exactness boundary of polynomial/rational.h.
#include "polynomial/rational.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <random>
#include <vector>

namespace dob {
namespace {

Rational Parse(const char* text) {
  StatusOr<Rational> q = ParseRational(text);
  EXPECT_TRUE(q.ok()) << text << ": " << q.status().message();
  return q.ok() ? *q : Rational(-999);
}

// Numbers are read exactly as written, never through a double.
TEST(ParseRationalTest, DecimalsAreExact) {
  EXPECT_EQ(Parse("0.2"), Rational(1, 5));
  EXPECT_EQ(Parse("-3e-2"), Rational(-3, 100));
  EXPECT_EQ(Parse("1.5E+3"), Rational(1500));
  EXPECT_EQ(Parse(".5"), Rational(1, 2));
  EXPECT_EQ(Parse("7."), Rational(7));
  EXPECT_EQ(Parse("+12"), Rational(12));
  EXPECT_EQ(Parse("  42  "), Rational(42));
  EXPECT_EQ(Parse("0.1"), Rational(1, 10));  // 0.1 has no exact double; here it is exact
  EXPECT_EQ(Parse("123456789012345678901234567890"), Rational(Integer("123456789012345678901234567890")));
}

// Short decimals take a machine-word path, long ones the big-integer one: both exact, at the
// seam (18 and 19 digits, 18 fraction digits) and with signs and zeros.
TEST(ParseRationalTest, ShortAndLongDecimalsAgree) {
  EXPECT_EQ(Parse("999999999999999999"), Rational(Integer("999999999999999999")));
  EXPECT_EQ(Parse("9999999999999999999"), Rational(Integer("9999999999999999999")));
  EXPECT_EQ(Parse("0.000000000000000001"), Rational(Integer(1), Integer("1000000000000000000")));
  EXPECT_EQ(Parse("0.0000000000000000001"), Rational(Integer(1), Integer("10000000000000000000")));
  EXPECT_EQ(Parse("-1234567890.12345678"), MakeRational(Integer("-123456789012345678"), Integer("100000000")));
  EXPECT_EQ(Parse("-0.0"), Rational(0));
  EXPECT_EQ(Parse("-146.44"), Rational(-3661, 25));
  EXPECT_EQ(Parse("146.44e-2"), Rational(3661, 2500));
  EXPECT_EQ(Parse("1.25e1"), Rational(25, 2));
}

// MultiplyInto's shortcuts (integers, a factor 1) give mpq_mul's canonical result.
TEST(RationalTest, MultiplyIntoMatchesMpqMul) {
  const std::vector<Rational> values = {Rational(0), Rational(1), Rational(-1), Rational(7), Rational(-12),
                                        Rational(3, 4), Rational(-5, 6), Rational(27, 2), Rational(1, 3),
                                        Rational(Integer("123456789012345678901234567890"))};
  for (const auto& a : values) {
    for (const auto& b : values) {
      Rational out(99), expected;
      MultiplyInto(out, a, b);
      mpq_mul(expected.get_mpq_t(), a.get_mpq_t(), b.get_mpq_t());
      EXPECT_EQ(out, expected) << a << " * " << b;
      EXPECT_EQ(mpz_cmp_ui(out.get_den_mpz_t(), 0) > 0, true);
      Rational canonical = out;
      canonical.canonicalize();
      EXPECT_TRUE(mpq_equal(canonical.get_mpq_t(), out.get_mpq_t())) << a << " * " << b;
    }
  }
}

TEST(ParseRationalTest, Fractions) {
  EXPECT_EQ(Parse("1/5"), Rational(1, 5));
  EXPECT_EQ(Parse("-2/4"), Rational(-1, 2));
  EXPECT_EQ(Parse("0.5/3"), Rational(1, 6));
}

TEST(ParseRationalTest, RejectsWhatIsNotANumber) {
  for (const char* bad : {"", " ", "abc", "1 2", "0x10", "inf", "nan", "1e", "--1", "1/", "/2", "1/-2", "1.2.3", "e5", "1/0"}) {
    StatusOr<Rational> q = ParseRational(bad);
    EXPECT_FALSE(q.ok()) << bad;
    EXPECT_EQ(q.status().code(), StatusCode::kInvalidArgument) << bad;
  }
}

// The exponent becomes an exact power of ten: it is capped, and the cap is a limit, not a syntax error.
TEST(ParseRationalTest, ExponentCap) {
  EXPECT_EQ(Parse("1e400"), Rational(Integer("1" + std::string(400, '0'))));
  StatusOr<Rational> big = ParseRational("1e401");
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.status().code(), StatusCode::kLimitExceeded);
  EXPECT_EQ(ParseRational("1e999999999999999999").status().code(), StatusCode::kLimitExceeded);
  RationalParseLimits tight;
  tight.max_exponent = 3;
  EXPECT_TRUE(ParseRational("1e3", tight).ok());
  EXPECT_EQ(ParseRational("1e4", tight).status().code(), StatusCode::kLimitExceeded);
}

TEST(ParseRationalTest, LengthLimit) {
  RationalParseLimits tight;
  tight.max_length = 5;
  EXPECT_TRUE(ParseRational("12345", tight).ok());
  EXPECT_EQ(ParseRational("123456", tight).status().code(), StatusCode::kLimitExceeded);
}

// ToDouble rounds to nearest (mpq_get_d would truncate).
TEST(ToDoubleTest, RoundsToNearest) {
  EXPECT_EQ(ToDouble(Rational(1, 3)), 1.0 / 3.0);
  EXPECT_EQ(ToDouble(Rational(2, 3)), 2.0 / 3.0);
  EXPECT_EQ(ToDouble(Rational(1, 10)), 0.1);
  EXPECT_EQ(ToDouble(Rational(-7, 3)), -7.0 / 3.0);
  // Integers: exact below 2^53, nearest (ties to even) above: 2^53 + 1 → 2^53, 2^53 + 3 → 2^53 + 4.
  EXPECT_EQ(ToDouble(Integer(-123456789)), -123456789.0);
  EXPECT_EQ(ToDouble(Integer("9007199254740993")), 9007199254740992.0);
  EXPECT_EQ(ToDouble(Integer("9007199254740995")), 9007199254740996.0);
  EXPECT_EQ(ToDouble(Integer("-1000000000000000000000")), -1e21);
}

// ToDouble of a fraction is the nearest double (ties to even), on both of its paths (machine-word
// parts below 2^53, and the rest), checked in exact arithmetic against the neighbouring doubles.
TEST(ToDoubleTest, NearestOfFractions) {
  const auto check = [](const Rational& q) {
    const double d = ToDouble(q);
    const Rational error = abs(Rational(d) - q);
    EXPECT_LE(error, abs(Rational(std::nextafter(d, HUGE_VAL)) - q)) << q;
    EXPECT_LE(error, abs(Rational(std::nextafter(d, -HUGE_VAL)) - q)) << q;
  };
  unsigned long state = 99;
  const auto next = [&state](unsigned long bound) {
    state = state * 6364136223846793005UL + 1442695040888963407UL;
    return static_cast<long>((state >> 11) % bound);
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const unsigned long bound = trial % 2 == 0 ? (1UL << 53) : (1UL << 62);  // both paths
    check(MakeRational(Integer(next(bound) - next(bound)), Integer(1 + next(bound))));
  }
  EXPECT_EQ(ToDouble(Rational(1, 3)), 1.0 / 3.0);
  EXPECT_EQ(ToDouble(Rational(0)), 0.0);
  EXPECT_EQ(ToDouble(MakeRational(Integer((1L << 53) - 1), Integer(1L << 52))), 2.0 - 0x1p-52);
}

TEST(ToDecimalTest, Rounding) {
  EXPECT_EQ(ToDecimal(Rational(2, 3), 4), "0.6667");
  EXPECT_EQ(ToDecimal(Rational(2, 3), 4, DecimalRounding::kFloor), "0.6666");
  EXPECT_EQ(ToDecimal(Rational(-2, 3), 4, DecimalRounding::kFloor), "-0.6667");
  EXPECT_EQ(ToDecimal(Rational(-2, 3), 4, DecimalRounding::kCeil), "-0.6666");
  EXPECT_EQ(ToDecimal(Rational(5), 2), "5.00");
  EXPECT_EQ(ToDecimal(Rational(1, 200), 2), "0.01");
  EXPECT_EQ(ToDecimal(Rational(7, 2), 0), "4");
  EXPECT_EQ(ToDecimal(Rational(-1, 200), 2), "-0.01");  // halves round away from zero
  EXPECT_EQ(ToDecimal(Rational(-7, 2), 0), "-4");
  EXPECT_EQ(ToDecimal(Rational(-1, 1000), 2), "0.00");  // rounds to zero: no sign
  EXPECT_EQ(ToDecimal(Rational(1, 3), 30), "0." + std::string(30, '3'));
  // Digit counts at powers of ten (GMP's size estimate may be one too many), beyond 2^64, and
  // beyond the table of powers of ten (64 digits).
  EXPECT_EQ(ToDecimal(Rational(99999, 1000), 3), "99.999");
  EXPECT_EQ(ToDecimal(Rational(100000, 1000), 3), "100.000");
  EXPECT_EQ(ToDecimal(Rational(Integer("-123456789012345678901234567890")), 1), "-123456789012345678901234567890.0");
  EXPECT_EQ(ToDecimal(Rational(2, 3), 70), "0." + std::string(69, '6') + "7");
  EXPECT_EQ(ToDecimal(Rational(-2, 3), 70, DecimalRounding::kCeil), "-0." + std::string(70, '6'));
  EXPECT_EQ(ToDecimal(MakeRational(1234567, 1000), 2), "1234.57");
  EXPECT_EQ(ToString(Rational(-6) / 4), "-3/2");
}

// ToString prints machine-word fractions itself and the rest through GMP: the two agree with
// GMP's own text everywhere, at the edges of a long too.
TEST(RationalTest, ToStringMatchesGmp) {
  const Integer big("9223372036854775808");  // 2^63: just beyond a long
  std::vector<Rational> cases = {Rational(0), Rational(1), Rational(-1), Rational(7, 3), Rational(-7, 3),
                                 Rational(Integer(LONG_MIN)), Rational(Integer(LONG_MAX)), MakeRational(Integer(LONG_MIN), 3),
                                 MakeRational(1, Integer(LONG_MAX)), MakeRational(-1, Integer(LONG_MAX)),
                                 Rational(big), Rational(-big), MakeRational(1, big), MakeRational(Integer(LONG_MIN), big),
                                 MakeRational(big * big + 1, 7)};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 500; ++i) {
    const auto bits = static_cast<int>(rng() % 70);
    Integer n = static_cast<long>(rng() >> 1), d = static_cast<long>((rng() >> 1) | 1);
    mpz_fdiv_q_2exp(n.get_mpz_t(), n.get_mpz_t(), static_cast<mp_bitcnt_t>(bits % 63));
    if (rng() % 2) n = -n * (bits > 60 ? big : Integer(1));
    cases.push_back(MakeRational(n, d));
  }
  for (const auto& q : cases) EXPECT_EQ(ToString(q), q.get_str(10)) << q.get_str(10);
  EXPECT_EQ(ToString(MakeRational(Integer(LONG_MIN), 1)), "-9223372036854775808");
}

// Simplest rationals by hand (continued fractions): the smallest denominator in the open
// interval, then the smallest |numerator|; and, on a grid, against a brute-force search.
TEST(SimplestBetweenTest, ByHandAndByBruteForce) {
  EXPECT_EQ(SimplestBetween(Rational(1, 3), Rational(1, 2)), Rational(2, 5));
  EXPECT_EQ(SimplestBetween(0, Rational(1, 3)), Rational(1, 4));
  EXPECT_EQ(SimplestBetween(0, 1), Rational(1, 2));
  EXPECT_EQ(SimplestBetween(1, 2), Rational(3, 2));
  EXPECT_EQ(SimplestBetween(Rational(5, 2), Rational(7, 2)), 3);
  EXPECT_EQ(SimplestBetween(Rational(-1, 2), Rational(1, 3)), 0);
  EXPECT_EQ(SimplestBetween(Rational(-7, 2), Rational(-5, 2)), -3);
  EXPECT_EQ(SimplestBetween(Rational(314159, 100000), Rational(31416, 10000)), Rational(355, 113));
  EXPECT_EQ(SimplestBetween(2, 3), Rational(5, 2));  // open: neither end
  for (int p1 = -12; p1 <= 12; ++p1) {
    for (int q1 = 1; q1 <= 6; ++q1) {
      for (int p2 = -12; p2 <= 12; ++p2) {
        for (int q2 = 1; q2 <= 6; ++q2) {
          const Rational a = MakeRational(p1, q1), b = MakeRational(p2, q2);
          if (!(a < b)) continue;
          Rational best;
          bool found = false;
          for (int q = 1; q <= 40 && !found; ++q) {  // smallest denominator, then |numerator|
            for (int k = 0; k <= 12 * q && !found; ++k) {
              for (int sign : {1, -1}) {
                const Rational x = MakeRational(sign * k, q);
                if (a < x && x < b) {
                  best = x;
                  found = true;
                  break;
                }
              }
            }
          }
          ASSERT_TRUE(found);
          EXPECT_EQ(SimplestBetween(a, b), best) << a << " " << b;
        }
      }
    }
  }
}

}  // namespace
}  // namespace dob
