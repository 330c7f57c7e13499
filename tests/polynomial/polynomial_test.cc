// Arithmetic identities and Euclidean algorithms of polynomial/polynomial.h.
#include "polynomial/polynomial.h"

#include <gtest/gtest.h>

namespace dob {
namespace {

Polynomial P(std::vector<Rational> ascending) { return Polynomial(std::move(ascending)); }

TEST(PolynomialTest, NoLeadingZeros) {
  EXPECT_EQ(P({1, 2, 0, 0}).degree(), 1);
  EXPECT_TRUE(P({0, 0}).is_zero());
  EXPECT_EQ(P({0, 0}).degree(), -1);
  EXPECT_EQ(P({1, 1}) - P({0, 1}), P({1}));
  EXPECT_EQ((P({1, 1}) - P({1, 1})).degree(), -1);
}

TEST(PolynomialTest, ArithmeticIdentities) {
  Polynomial a = P({-1, 1}), b = P({1, 1});  // x - 1, x + 1
  EXPECT_EQ(a * b, P({-1, 0, 1}));
  Polynomial c = P({Rational(1, 5), -3, Rational(7, 2)});
  EXPECT_EQ((a + b) * c, a * c + b * c);
  EXPECT_EQ(P({Rational(-2, 3)}) * c, P({Rational(-2, 15), 2, Rational(-7, 3)}));  // a constant on either side
  EXPECT_EQ(c * P({1}), c);
  EXPECT_EQ(Power(b, 3), P({1, 3, 3, 1}));
  EXPECT_EQ(c.Evaluate(2), Rational(1, 5) - 6 + 14);
  EXPECT_EQ(P({5, 3, 4}).Derivative(), P({3, 8}));
  EXPECT_EQ(P({2, -31, 9}).ToString("g"), "9*g^2 - 31*g + 2");
}

TEST(PolynomialTest, DivisionAndGcd) {
  Polynomial f = P({-1, 0, 0, 1});  // x^3 - 1
  Polynomial g = P({-1, 1});        // x - 1
  PolynomialDivision d = DivideWithRemainder(f, g);
  EXPECT_EQ(d.quotient, P({1, 1, 1}));
  EXPECT_TRUE(d.remainder.is_zero());
  PolynomialDivision e = DivideWithRemainder(P({1, 0, 1}), g);  // x^2+1 = (x+1)(x-1) + 2
  EXPECT_EQ(e.quotient, P({1, 1}));
  EXPECT_EQ(e.remainder, P({2}));
  // gcd((x-1)(x+2), (x-1)(x+3)) = x - 1, monic
  EXPECT_EQ(Gcd(P({-1, 1}) * P({2, 1}) * Rational(3), P({-1, 1}) * P({3, 1})), P({-1, 1}));
  EXPECT_EQ(Gcd(P({2, 1}), P({3, 1})), P({1}));
}

// Division by a monic divisor (no divisions by the leading coefficient) and by a non-monic
// one give q·b + r = a with deg r < deg b; proportional pairs (b = λ·a, answered without
// the certificate or Euclid) give a made monic, also for λ < 0 and equal polynomials.
TEST(PolynomialTest, DivisionIdentityAndProportionalGcd) {
  const Polynomial a = P({Rational(7, 3), -2, 0, Rational(5, 2), 1, -4});
  for (const Polynomial& b : {P({Rational(-1, 2), 1}), P({3, Rational(-2, 7), 1}), P({3, Rational(-2, 7), 6}),
                              P({0, 0, Rational(-9, 4)}), P({Rational(1, 3)})}) {
    PolynomialDivision d = DivideWithRemainder(a, b);
    EXPECT_EQ(d.quotient * b + d.remainder, a) << b.ToString();
    EXPECT_LT(d.remainder.degree(), b.degree()) << b.ToString();
  }
  EXPECT_EQ(DivideWithRemainder(P({-6, 11, -6, 1}), P({-2, 1})).quotient, P({3, -4, 1}));  // (x-1)(x-2)(x-3)/(x-2)
  const Polynomial n = P({Rational(27, 2), 1});  // s + 13.5
  EXPECT_EQ(Gcd(n, n), n);
  EXPECT_EQ(Gcd(P({27, 2}), n), n);
  EXPECT_EQ(Gcd(n, P({Rational(-27, 4), Rational(-1, 2)})), n);
  EXPECT_EQ(Gcd(P({1, 3, 2}) * Rational(5, 7), P({1, 3, 2})), P({Rational(1, 2), Rational(3, 2), 1}));
  // Same degree and leading coefficient but not proportional: the full path.
  EXPECT_EQ(Gcd(P({2, 3, 1}), P({3, 4, 1})), P({1, 1}));  // (x+1)(x+2), (x+1)(x+3)
  EXPECT_EQ(Gcd(P({2, 3, 1}), P({2, 4, 1})), P({1}));
}

// Gcd settles coprime pairs with a certificate modulo 2^61 − 1 and computes the rest; both
// against Euclid over Q written out here, on random products with and without shared factors,
// and on a leading coefficient the prime divides (no certificate possible: the full path).
TEST(PolynomialTest, GcdAgreesWithEuclidOverQ) {
  const auto euclid = [](Polynomial x, Polynomial y) {
    while (!y.is_zero()) {
      Polynomial r = DivideWithRemainder(x, y).remainder;
      x = std::move(y);
      y = std::move(r);
    }
    return x * Rational(1 / x.leading());
  };
  unsigned state = 12345;
  const auto next = [&state](int bound) {
    state = state * 1103515245u + 12345u;
    return static_cast<int>((state >> 8) % static_cast<unsigned>(2 * bound + 1)) - bound;
  };
  const auto factor = [&] { return P({Rational(next(9)), Rational(next(3) == 0 ? 1 : next(3))}); };
  int shared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Polynomial common = trial % 3 == 0 ? factor() : P({1});
    Polynomial a = common, b = common;
    for (int i = 0; i < 1 + trial % 4; ++i) a *= factor();
    for (int i = 0; i < 1 + trial % 3; ++i) b *= factor();
    if (a.degree() < 1 || b.degree() < 1) continue;
    const Polynomial expected = euclid(a, b);
    EXPECT_EQ(Gcd(a, b), expected) << a.ToString() << " | " << b.ToString();
    shared += expected.degree() >= 1 ? 1 : 0;
  }
  EXPECT_GT(shared, 100);
  const Rational p61 = Rational(Integer("2305843009213693951"));
  EXPECT_EQ(Gcd(P({1, p61}), P({5, 1})), P({1}));
  EXPECT_EQ(Gcd(P({1, p61}) * P({5, 1}), P({5, 1}) * P({2, 3})), P({5, 1}));
}

// The certificate itself on large coefficients (beyond 2^61, so that the reduction modulo the
// prime and its products are exercised): pairs with a shared factor are never "certainly
// coprime"; coprime pairs (Euclid over Q says so) are, but for the rare prime-divides case.
TEST(PolynomialTest, CoprimalityCertificateOnLargeCoefficients) {
  unsigned long long state = 987654321ULL;
  const auto big = [&state]() {
    Integer n = 0;
    for (int limb = 0; limb < 3; ++limb) {  // ~90 bits, either sign
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      n = n * Integer("4294967296") + Integer(static_cast<unsigned long>(state >> 33));
    }
    return (state >> 7) % 2 == 0 ? n : Integer(-n);
  };
  const auto random_polynomial = [&](int degree) {
    std::vector<Integer> c;
    for (int k = 0; k <= degree; ++k) c.push_back(big());
    if (c.back() == 0) c.back() = 1;
    return c;
  };
  const auto times = [](const std::vector<Integer>& a, const std::vector<Integer>& b) {
    std::vector<Integer> c(a.size() + b.size() - 1, Integer(0));
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
    }
    return c;
  };
  int certified = 0, certified_rational = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<Integer> f = random_polynomial(1 + trial % 3), g = random_polynomial(1 + trial % 2),
                               h = random_polynomial(2);
    EXPECT_FALSE(CertainlyCoprime(times(f, g), times(f, h))) << trial;
    // Coprime or not by Euclid over Q (Gcd itself would ask the certificate first).
    Polynomial x = FromIntegerCoefficients(g), y = FromIntegerCoefficients(h);
    while (!y.is_zero()) {
      Polynomial r = DivideWithRemainder(x, y).remainder;
      x = std::move(y);
      y = std::move(r);
    }
    const bool coprime = x.degree() == 0;
    // The rational form: the same polynomials divided by large integers (a unit mod p unless
    // p divides it) must give the same verdict.
    const Rational d1(Integer("1000000000000000000007")), d2(Integer("3") * Integer("4294967311"));
    const Polynomial rg = FromIntegerCoefficients(g) * Rational(1 / d1), rh = FromIntegerCoefficients(h) * Rational(1 / d2);
    EXPECT_FALSE(CertainlyCoprime(FromIntegerCoefficients(times(f, g)) * Rational(1 / d2), rh * FromIntegerCoefficients(f))) << trial;
    if (coprime) {
      certified += CertainlyCoprime(g, h) ? 1 : 0;
      certified_rational += CertainlyCoprime(rg, rh) ? 1 : 0;
    } else {
      EXPECT_FALSE(CertainlyCoprime(g, h)) << trial;
      EXPECT_FALSE(CertainlyCoprime(rg, rh)) << trial;
    }
  }
  EXPECT_GE(certified, 199);
  EXPECT_GE(certified_rational, 199);
  // A denominator the prime divides: no certificate (the image is undefined).
  const Rational p61(Integer("2305843009213693951"));
  EXPECT_FALSE(CertainlyCoprime(Polynomial({1, Rational(1) / p61}), Polynomial({2, 1})));
  EXPECT_TRUE(CertainlyCoprime(Polynomial({1, Rational(1, 3)}), Polynomial({2, 1})));
}

// AddMultiple is p += c·q without the temporary; it trims what cancels.
TEST(PolynomialTest, AddMultiple) {
  Polynomial p = P({1, Rational(2, 3), 5});
  p.AddMultiple(P({Rational(1, 2), 0, 0, 7}), Rational(-4, 3));
  EXPECT_EQ(p, P({Rational(1, 3), Rational(2, 3), 5, Rational(-28, 3)}));
  Polynomial q = P({1, 2, 3});
  q.AddMultiple(P({2, 4, 6}), Rational(-1, 2));
  EXPECT_TRUE(q.is_zero());
  Polynomial zero;
  zero.AddMultiple(P({0, 3}), 2);
  EXPECT_EQ(zero, P({0, 6}));
}

TEST(PolynomialTest, SquareFreeAndPrimitive) {
  Polynomial p = P({-1, 1}) * P({-1, 1}) * P({2, 1});  // (x-1)^2 (x+2)
  EXPECT_EQ(SquareFreePart(p), P({-1, 1}) * P({2, 1}));
  // 4(2x^2 - 31x + 9)/3 → 2x^2 - 31x + 9 (ascending 9, -31, 2)
  std::vector<Integer> c = PrimitiveIntegerCoefficients(P({12, Rational(-124, 3), Rational(8, 3)}));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], 9);
  EXPECT_EQ(c[1], -31);
  EXPECT_EQ(c[2], 2);
  EXPECT_EQ(PrimitivePart(P({1, -2})), P({-1, 2}));  // positive leading coefficient
}

}  // namespace
}  // namespace dob
