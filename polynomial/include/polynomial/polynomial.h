// Univariate polynomials over Q.
//
// Convention: coefficients are stored in ASCENDING powers (coefficients()[k] multiplies x^k);
// the wire format's descending order is converted in proto/. Invariant, enforced by every
// constructor and operation: no leading zeros, so the zero polynomial has no coefficients and
// degree() == -1. All arithmetic is exact.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "polynomial/rational.h"

namespace dob {

class Polynomial {
 public:
  Polynomial() = default;  // the zero polynomial
  explicit Polynomial(std::vector<Rational> ascending);
  static Polynomial Constant(const Rational& c);
  static Polynomial Monomial(const Rational& c, int power);  // c·x^power
  static Polynomial X() { return Monomial(1, 1); }

  int degree() const { return static_cast<int>(coefficients_.size()) - 1; }
  bool is_zero() const { return coefficients_.empty(); }
  const std::vector<Rational>& coefficients() const { return coefficients_; }
  // Coefficient of x^k; zero for k < 0 or k > degree().
  Rational coefficient(int k) const;
  // Leading coefficient; zero for the zero polynomial.
  Rational leading() const;

  Rational Evaluate(const Rational& x) const;  // Horner, exact
  Polynomial Derivative() const;

  Polynomial operator-() const;
  Polynomial& operator+=(const Polynomial& other);
  Polynomial& operator-=(const Polynomial& other);
  Polynomial& operator*=(const Polynomial& other);
  Polynomial& operator*=(const Rational& c);
  // *this += c·p, without a temporary polynomial.
  Polynomial& AddMultiple(const Polynomial& p, const Rational& c);
  friend Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
  friend Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(Polynomial a, const Rational& c) { return a *= c; }
  friend Polynomial operator*(const Rational& c, Polynomial a) { return a *= c; }
  friend bool operator==(const Polynomial& a, const Polynomial& b) {
    return a.coefficients_ == b.coefficients_;
  }

  // Human-readable form in descending powers, e.g. "2*x^2 - 31*x + 9".
  std::string ToString(const std::string& variable = "x") const;

 private:
  void Trim();
  std::vector<Rational> coefficients_;
};

// Prints ToString("x") (for test diagnostics and logs).
std::ostream& operator<<(std::ostream& out, const Polynomial& p);

// Power p^k for k >= 0.
Polynomial Power(const Polynomial& p, int k);

// Euclidean division a = q·b + r with deg r < deg b. Requires b != 0. Cost O(deg a · deg b).
struct PolynomialDivision {
  Polynomial quotient;
  Polynomial remainder;
};
PolynomialDivision DivideWithRemainder(const Polynomial& a, const Polynomial& b);

// Number of distinct real roots of p in the closed interval [a, b] (a <= b), by the Sturm
// sequence (IntegerSturmSequence) of p's square-free part, exactly. p != 0. Cost O(deg²)
// integer operations plus the square-free part's gcd.
int CountRealRootsIn(const Polynomial& p, const Rational& a, const Rational& b);

// Sign changes along `values`, zeros skipped; sign(v) is −1, 0 or +1 for each element.
template <class Range, class Sign>
int SignChanges(const Range& values, Sign sign) {
  int changes = 0, last = 0;
  for (const auto& v : values) {
    const int s = sign(v);
    if (s == 0) continue;
    if (last != 0 && s != last) ++changes;
    last = s;
  }
  return changes;
}

// A Sturm sequence of a square-free integer polynomial p (ascending, degree ≥ 1), in integers:
// S_0 = p, S_1 = p', then S_{k+1} = −rem(S_{k−1}, S_k) times a positive number — the
// pseudo-remainder with its sign corrected, made primitive — down to a non-zero constant.
// Sturm's theorem only reads signs, which positive multiples keep: the number of distinct roots
// in (a, b] is SturmVariationsAt(a) − SturmVariationsAt(b). Empty when p is not square-free (a
// remainder vanished before a constant). Cost O(deg²) integer operations.
std::vector<std::vector<Integer>> IntegerSturmSequence(const std::vector<Integer>& p);
// Sign changes of the sequence's values at x (exact, in integers), at 0 (constant terms: no
// evaluation) and at +∞ (leading coefficients).
int SturmVariationsAt(const std::vector<std::vector<Integer>>& sequence, const Rational& x);
int SturmVariationsAtZero(const std::vector<std::vector<Integer>>& sequence);
int SturmVariationsAtInfinity(const std::vector<std::vector<Integer>>& sequence);

// Monic greatest common divisor (zero when both are zero). CGAL's modular gcd on the primitive
// integer polynomials (elimination.cc): no coefficient explosion as in Euclid over Q.
Polynomial Gcd(const Polynomial& a, const Polynomial& b);

// p / gcd(p, p'), monic: same distinct roots, each simple. Zero stays zero.
Polynomial SquareFreePart(const Polynomial& p);

// The integer multiple of p with coprime coefficients and positive leading coefficient
// (p's "primitive part"), ascending. Requires p != 0.
std::vector<Integer> PrimitiveIntegerCoefficients(const Polynomial& p);

// True when a and b (integer coefficients, ascending, degree ≥ 1) are certainly coprime: their
// gcd modulo the prime 2^61 − 1, which divides neither leading coefficient, is a constant (the
// image of the gcd over Q divides both images, so a constant gcd mod p means a constant gcd over
// Q). False means "not shown": compute the gcd properly. Cost: O(deg²) word operations.
bool CertainlyCoprime(const std::vector<Integer>& a, const std::vector<Integer>& b);
// The same for rational coefficients (degrees ≥ 1), reduced modulo p directly (no integer
// polynomials formed); also "not shown" when p divides a denominator.
bool CertainlyCoprime(const Polynomial& a, const Polynomial& b);

// The derivative of the integer polynomial a (ascending), ascending; empty for a constant.
std::vector<Integer> IntegerDerivative(const std::vector<Integer>& a);

// q^n·a(p/q) for a of degree n (ascending integer coefficients, non-empty): a's value at p/q
// times a power of q, an integer, with a(p/q)'s sign when q > 0. Horner in place, the
// accumulators sized once (no regrowth). Cost O(n) multiplications.
Integer HomogeneousValue(const std::vector<Integer>& a, const Integer& p, const Integer& q);

// Same as a Polynomial with those integer coefficients.
Polynomial PrimitivePart(const Polynomial& p);

// The polynomial with these integer coefficients (ascending).
Polynomial FromIntegerCoefficients(const std::vector<Integer>& ascending);

}  // namespace dob
