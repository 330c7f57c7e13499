// Exact real-root isolation in integer arithmetic, in steps that look at the deadline. The one
// library call left is the gcd of a square-free part or of two defining polynomials (CGAL's
// modular gcd, elimination.cc).
#include "polynomial/real_roots.h"

#include <algorithm>
#include <exception>
#include <map>
#include <numeric>
#include <optional>

namespace dob {
namespace {

// Sign changes in the coefficient sequence (zeros skipped): an upper bound on the number of
// positive roots, with the same parity.
int SignVariations(const Polynomial& p) {
  return SignChanges(p.coefficients(), [](const Rational& c) { return sgn(c); });
}

// p / g0^j for the largest j: a root at 0 is not positive, and the rest isolates faster.
Polynomial WithoutRootAtZero(const Polynomial& p) {
  const std::vector<Rational>& a = p.coefficients();
  std::size_t j = 0;
  while (j < a.size() && a[j] == 0) ++j;
  if (j == 0) return p;
  return Polynomial(std::vector<Rational>(a.begin() + static_cast<std::ptrdiff_t>(j), a.end()));
}

// Roots are refined as soon as they are found, to 2^-48 of the width they were found with (but
// not below 2^-46 of their size): one certified double-precision bracket
// (AlgebraicNumber::RefineToWidth), after which almost every comparison and the gap samples are
// decided by the intervals alone, without the kernel's refinement by bisection (the encoder
// refines the numbers it prints further, itself).
constexpr unsigned long kRefinedBits = 48;

Status RefineFound(AlgebraicNumber& x, const Deadline& deadline) {
  if (x.is_rational()) return Status::Ok();
  // Never finer than 2^-46 of the root itself (positive roots: |x| > lower): that is what the
  // double-precision bracket certifies in one step, and enough to tell roots apart.
  Rational width = std::max(Rational(x.upper() - x.lower()), Rational(4 * abs(x.lower())));  // 2^-46·|lower| = 4·|lower|·2^-48
  mpq_div_2exp(width.get_mpq_t(), width.get_mpq_t(), kRefinedBits);
  DOB_RETURN_IF_ERROR(x.RefineToWidth(width, deadline));
  x.RecogniseRational();  // rational roots (the usual ones have small denominators) come back rational
  return Status::Ok();
}

// 1 + ⌈max |a_i| / |a_n|⌉: every root has |x| below it (Cauchy's bound, strict).
Integer RootBound(const std::vector<Integer>& a) {
  Integer largest = 0;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (mpz_cmpabs(a[i].get_mpz_t(), largest.get_mpz_t()) > 0) largest = abs(a[i]);
  }
  Integer lead = abs(a.back()), bound;
  mpz_cdiv_q(bound.get_mpz_t(), largest.get_mpz_t(), lead.get_mpz_t());
  return bound + 1;
}

// 2^e, exactly: bisection points that stay short.
Rational PowerOfTwo(long e) {
  Rational r(1);
  if (e >= 0) {
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  } else {
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  }
  return r;
}

// log2 x roughly (x > 0 rational): within one of it.
long RoughLog2(const Rational& x) {
  return static_cast<long>(mpz_sizeinbase(x.get_num_mpz_t(), 2)) - static_cast<long>(mpz_sizeinbase(x.get_den_mpz_t(), 2));
}

// The positive roots of a square-free primitive integer polynomial p without a root at 0,
// ascending, by Sturm's theorem: the sequence's sign variations at 0 and at +∞ count them, and
// bisection of (2^-a, 2^b) — dyadic bounds outside which p has no root, from Cauchy's bound of
// p and of its reverse — until each piece holds one. Bisection is geometric while a piece spans
// more than a factor 8 (roots differ in scale more than in value), else at the midpoint.
// nullopt when a bisection point is itself a root or after 64 bisections (roots too close):
// the caller falls back to Descartes' method then. For the small degrees of Kharitonov
// conditions this is a few dozen integer operations per point, where Descartes spends ~10× more.
std::optional<std::vector<AlgebraicNumber>> SturmPositiveRoots(const std::vector<Integer>& p) {
  const std::vector<std::vector<Integer>> s = IntegerSturmSequence(p);
  if (s.empty()) return std::nullopt;
  const int at_zero = SturmVariationsAtZero(s);
  const int at_infinity = SturmVariationsAtInfinity(s);
  std::vector<AlgebraicNumber> out;
  if (at_zero == at_infinity) return out;
  const std::vector<Integer> reversed(p.rbegin(), p.rend());
  struct Piece {
    Rational a, b;
    int at_a, at_b;  // sign variations at the ends
  };
  // Positive roots lie in (1/B(reverse), B(p)), and these powers of two are outside it.
  std::vector<Piece> pieces = {{PowerOfTwo(-static_cast<long>(mpz_sizeinbase(RootBound(reversed).get_mpz_t(), 2))),
                                PowerOfTwo(static_cast<long>(mpz_sizeinbase(RootBound(p).get_mpz_t(), 2))), at_zero,
                                at_infinity}};
  for (int bisections = 0; !pieces.empty();) {
    Piece piece = std::move(pieces.back());
    pieces.pop_back();
    if (piece.at_a - piece.at_b == 1) {
      out.push_back(AlgebraicNumber::FromIntegerPolynomial(p, std::move(piece.a), std::move(piece.b)));
      continue;
    }
    if (++bisections > 64) return std::nullopt;
    Rational m;
    const long la = RoughLog2(piece.a), lb = RoughLog2(piece.b);
    if (lb - la > 3) m = PowerOfTwo((la + lb) / 2);
    if (!(m > piece.a && m < piece.b)) m = (piece.a + piece.b) / 2;
    if (sgn(HomogeneousValue(p, m.get_num(), m.get_den())) == 0) return std::nullopt;
    const int at_m = SturmVariationsAt(s, m);
    // The right piece first: the left one is taken next, so the roots come out ascending.
    if (at_m > piece.at_b) pieces.push_back({m, std::move(piece.b), at_m, piece.at_b});
    if (piece.at_a > at_m) pieces.push_back({std::move(piece.a), m, piece.at_a, at_m});
  }
  return out;
}

// a(x) ← a(x + c) in place (ascending, c ≥ 0): the Horner scheme's O(d²) multiply-adds (only
// additions for c = 1). False, `a` half shifted, once `deadline` has expired: it is looked at
// every 16 rows, each row at most d operations (a shift of a degree-1500 polynomial with
// thousand-digit coefficients takes a good fraction of a second in all).
bool TaylorShift(std::vector<Integer>& a, const Integer& c, const Deadline& deadline) {
  const std::size_t n = a.size();
  const bool one = c == 1, word = c.fits_ulong_p();
  const unsigned long small = word ? c.get_ui() : 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (i % 16 == 0 && deadline.expired()) return false;
    for (std::size_t j = n - 1; j-- > i;) {
      mpz_ptr target = a[j].get_mpz_t();
      if (one) {
        mpz_add(target, target, a[j + 1].get_mpz_t());
      } else if (word) {
        mpz_addmul_ui(target, a[j + 1].get_mpz_t(), small);
      } else {
        mpz_addmul(target, a[j + 1].get_mpz_t(), c.get_mpz_t());
      }
    }
  }
  return true;
}

// Descartes' method (the Collins–Akritas bisection) for the positive roots of a square-free
// primitive integer polynomial p of degree ≥ 2 without a root at 0, ascending: every positive
// root lies in (0, 2^b) with 2^b above Cauchy's bound; q(x) = p(2^b·x) has them in (0, 1), and a
// piece (c/2^k, (c+1)/2^k) of that is decided by the sign variations of the coefficients of
// (x+1)^d·r(1/(x+1)) with r(x) = 2^(kd)·q((c + x)/2^k): an upper bound on r's roots in (0, 1) of the
// same parity, exact at 0 and 1 — none, one (an isolating interval), or bisect. A midpoint that is
// a root is kept as a rational root; the pieces beside it keep it at an end, and their defining
// polynomial has its linear factor divided out, so no endpoint is a root of it. Each piece's r is
// formed from q afresh (a scaling and a Taylor shift by c), so memory stays that of one
// polynomial whatever the depth. This is the method CGAL's kernel runs too, in steps that can be
// stopped: the deadline is looked at inside every Taylor shift, so a degree-450 condition with
// 7,000-bit coefficients (44 s in CGAL) stops within milliseconds of it. Ascending output.
StatusOr<std::vector<AlgebraicNumber>> DescartesPositiveRoots(const std::vector<Integer>& p, const Deadline& deadline) {
  constexpr const char* kStage = "the isolation of a polynomial's roots";
  const std::size_t d = p.size() - 1;
  // 2^b above Fujiwara's bound 2·max_i |a_(d−i)/a_d|^(1/i) on every root, in bits from above.
  // (Cauchy's bound can be thousands of bits larger, and q's coefficients grow by b bits per
  // power.)
  long most = 0;
  const long lead_bits = static_cast<long>(mpz_sizeinbase(p[d].get_mpz_t(), 2)) - 1;  // |a_d| ≥ 2^lead_bits
  for (std::size_t i = 1; i <= d; ++i) {
    if (p[d - i] == 0) continue;
    const long excess = static_cast<long>(mpz_sizeinbase(p[d - i].get_mpz_t(), 2)) - lead_bits;  // ratio < 2^excess
    const long li = static_cast<long>(i);
    most = std::max(most, excess > 0 ? (excess + li - 1) / li : 0);  // ⌈excess / i⌉
  }
  const unsigned long b = static_cast<unsigned long>(most) + 2;  // one for the factor 2, one to be strict
  struct Piece {
    Integer c;
    unsigned long k;
  };
  std::vector<Piece> pending = {{Integer(0), 0}};
  std::vector<std::pair<Rational, Rational>> isolated;  // (lo, hi) in p's variable
  std::vector<Rational> rational_roots;                 // midpoints that are roots
  std::vector<Integer> r, test;
  // The piece (c/2^k, (c+1)/2^k) of q's (0, 1) in p's variable: c·2^(b−k) + (0, 2^(b−k)).
  const auto end = [b](const Integer& c, unsigned long k) {
    Rational x(c);
    if (k <= b) {
      mpq_mul_2exp(x.get_mpq_t(), x.get_mpq_t(), b - k);
    } else {
      mpq_div_2exp(x.get_mpq_t(), x.get_mpq_t(), k - b);
    }
    return x;
  };
  while (!pending.empty()) {
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    Piece piece = std::move(pending.back());
    pending.pop_back();
    // r's coefficient i is p_i·2^(b·i + k·(d−i)) (q(x) = p(2^b·x), then x → x/2^k, times
    // 2^(kd)), shifted by c afterwards. Common factors of two are dropped (a positive multiple
    // has the same roots).
    r = p;
    mp_bitcnt_t twos = ~mp_bitcnt_t{0};
    for (std::size_t i = 0; i <= d; ++i) {
      mpz_mul_2exp(r[i].get_mpz_t(), r[i].get_mpz_t(), b * i + piece.k * (d - i));
      if (r[i] != 0) twos = std::min(twos, mpz_scan1(r[i].get_mpz_t(), 0));
    }
    for (auto& x : r) mpz_fdiv_q_2exp(x.get_mpz_t(), x.get_mpz_t(), twos);
    if (piece.c != 0 && !TaylorShift(r, piece.c, deadline)) return deadline.Check(kStage);
    test.assign(r.rbegin(), r.rend());  // x^d·r(1/x), then shifted by one
    if (!TaylorShift(test, Integer(1), deadline)) return deadline.Check(kStage);
    const int variations = SignChanges(test, [](const Integer& x) { return sgn(x); });
    if (variations == 0) continue;
    if (variations == 1) {
      isolated.emplace_back(end(piece.c, piece.k), end(piece.c + 1, piece.k));
      continue;
    }
    const Integer left = 2 * piece.c;
    const Rational middle = end(left + 1, piece.k + 1);
    if (sgn(HomogeneousValue(p, middle.get_num(), middle.get_den())) == 0) rational_roots.push_back(middle);
    pending.push_back({left + 1, piece.k + 1});  // the right half after the left
    pending.push_back({left, piece.k + 1});
  }
  // Divides the linear factor of a rational root x = u/v out of a (a(x) = (v·x − u)·b(x), b
  // integer by Gauss's lemma).
  const auto divide_out = [](std::vector<Integer> a, const Rational& x) {
    const Integer& u = x.get_num();
    const Integer& v = x.get_den();
    std::vector<Integer> quotient(a.size() - 1);
    Integer carry;  // b_{i−1} = (a_i + u·b_i) / v, from the top
    for (std::size_t i = a.size() - 1; i >= 1; --i) {
      carry = a[i];
      if (i < quotient.size()) mpz_addmul(carry.get_mpz_t(), u.get_mpz_t(), quotient[i].get_mpz_t());
      mpz_divexact(quotient[i - 1].get_mpz_t(), carry.get_mpz_t(), v.get_mpz_t());
    }
    return quotient;
  };
  std::vector<AlgebraicNumber> out;
  out.reserve(isolated.size() + rational_roots.size());
  for (const Rational& x : rational_roots) out.emplace_back(x);
  for (auto& [lo, hi] : isolated) {
    std::vector<Integer> defining = p;
    for (const Rational* e : {&lo, &hi}) {
      if (std::find(rational_roots.begin(), rational_roots.end(), *e) != rational_roots.end()) {
        defining = divide_out(std::move(defining), *e);
      }
    }
    out.push_back(AlgebraicNumber::FromIntegerPolynomial(std::move(defining), std::move(lo), std::move(hi)));
  }
  std::sort(out.begin(), out.end(), [](const AlgebraicNumber& x, const AlgebraicNumber& y) {
    return x.lower() != y.lower() ? x.lower() < y.lower() : x.upper() < y.upper();
  });
  return out;
}

// Up to this degree a square-free polynomial's positive roots are isolated by its Sturm
// sequence (SturmPositiveRoots) before Descartes' method: the integer remainders stay short there.
constexpr std::size_t kSturmMaxDegree = 6;

// The positive roots of one primitive integer polynomial of degree ≥ 2 without a root at 0,
// ascending, refined. A quadratic with two sign variations is settled by its discriminant.
// Otherwise, with p square-free (a modular certificate that p and p' are coprime): one sign
// variation means exactly one positive root, isolated by (0, Cauchy bound); up to degree
// kSturmMaxDegree the Sturm sequence counts and isolates them. What is left (higher degrees,
// roots the bisection could not part) goes to DescartesPositiveRoots; a p not shown square-free
// first loses its repeated factors (one gcd: CGAL's modular gcd, the one step here that cannot be
// stopped, with the deadline looked at before and after it).
StatusOr<std::vector<AlgebraicNumber>> PositiveRootsOf(const std::vector<Integer>& key, int sign_variations,
                                                       const Deadline& deadline) {
  std::vector<AlgebraicNumber> out;
  if (key.size() == 3 && sign_variations == 2) {
    // c + b·x + a·x² with signs +, −, +: both roots positive or none. The discriminant decides;
    // when positive, the vertex −b/(2a) (where p = −D/(4a) < 0) separates the two roots.
    const Integer discriminant = key[1] * key[1] - 4 * key[0] * key[2];
    if (sgn(discriminant) > 0) {
      const Rational vertex = MakeRational(-key[1], 2 * key[2]);
      out.push_back(AlgebraicNumber::FromIntegerPolynomial(key, Rational(0), vertex));
      out.push_back(AlgebraicNumber::FromIntegerPolynomial(key, vertex, Rational(RootBound(key))));
    } else if (sgn(discriminant) == 0) {
      out.emplace_back(MakeRational(-key[1], 2 * key[2]));  // the double root
    }
    for (auto& x : out) DOB_RETURN_IF_ERROR(RefineFound(x, deadline));
    return out;
  }
  const bool square_free = CertainlyCoprime(key, IntegerDerivative(key));
  std::optional<std::vector<AlgebraicNumber>> sturm;
  if (sign_variations == 1 && square_free) {
    out.push_back(AlgebraicNumber::FromIntegerPolynomial(key, Rational(0), Rational(RootBound(key))));
  } else if (square_free && key.size() <= kSturmMaxDegree + 1 && (sturm = SturmPositiveRoots(key))) {
    out = std::move(*sturm);
  } else if (square_free) {
    DOB_ASSIGN_OR_RETURN(out, DescartesPositiveRoots(key, deadline));
  } else {
    DOB_RETURN_IF_ERROR(deadline.Check("the square-free part of a condition"));
    const std::vector<Integer> reduced = PrimitiveIntegerCoefficients(SquareFreePart(FromIntegerCoefficients(key)));
    DOB_RETURN_IF_ERROR(deadline.Check("the square-free part of a condition"));
    if (reduced.size() == 2) {
      Rational root(-reduced[0], reduced[1]);
      root.canonicalize();
      if (root > 0) out.emplace_back(root);
    } else if (reduced.size() > 2) {
      DOB_ASSIGN_OR_RETURN(out, DescartesPositiveRoots(reduced, deadline));
    }
  }
  for (auto& x : out) DOB_RETURN_IF_ERROR(RefineFound(x, deadline));
  return out;
}

// Sign variations of p (integer, ascending, degree ≥ 1) on the open interval (lo, hi), lo < hi
// rational: those of (1 + y)^d·p((lo + hi·y)/(1 + y)), Descartes' bound on p's roots there (0: none).
// With D a common denominator, A = lo·D and W = (hi − lo)·D, the polynomial Σ p_i·D^(d−i)·z^i is
// shifted by A and scaled by W, then reversed and shifted by one: integers throughout.
StatusOr<int> VariationsOn(const std::vector<Integer>& p, const Rational& lo, const Rational& hi, const Deadline& deadline) {
  constexpr const char* kStage = "a sign at an algebraic number";
  const std::size_t d = p.size() - 1;
  Integer den;
  mpz_lcm(den.get_mpz_t(), lo.get_den_mpz_t(), hi.get_den_mpz_t());
  const Integer a = lo.get_num() * (den / lo.get_den());
  const Integer w = hi.get_num() * (den / hi.get_den()) - a;
  std::vector<Integer> r = p;
  Integer power = 1;
  for (std::size_t i = d + 1; i-- > 0;) {  // r_i = p_i·D^(d−i)
    r[i] *= power;
    power *= den;
  }
  if (a != 0 && !TaylorShift(r, a, deadline)) return deadline.Check(kStage);
  power = 1;
  for (std::size_t i = 0; i <= d; ++i) {  // z = W·t
    r[i] *= power;
    power *= w;
  }
  std::vector<Integer> test(r.rbegin(), r.rend());
  if (!TaylorShift(test, Integer(1), deadline)) return deadline.Check(kStage);
  return SignChanges(test, [](const Integer& x) { return sgn(x); });
}

std::vector<Integer> DefiningIntegers(const AlgebraicNumber& x) { return PrimitiveIntegerCoefficients(x.defining_polynomial()); }

// Whether the irrational numbers a and b, whose isolating intervals overlap, are equal. Their
// defining polynomials have a common root in the intervals' intersection I iff their gcd g has one
// there, and then it is the one root of either in its interval: a = b. I's ends are ends of a's or
// b's interval, never roots of that polynomial, so never of g, and g (a factor of a square-free
// polynomial with one root in I at most) has a root in I iff it changes sign across I. The same
// defining polynomial (the usual case: one condition met twice) needs no gcd; coprime ones (a
// modular certificate) none either. The gcd is CGAL's (modular, it cannot be stopped).
StatusOr<bool> SameNumber(const AlgebraicNumber& a, const AlgebraicNumber& b, const Deadline& deadline) {
  const Rational& lo = std::max(a.lower(), b.lower());
  const Rational& hi = std::min(a.upper(), b.upper());
  if (!(lo < hi)) return false;  // the open intervals are disjoint
  const auto changes_sign = [&](const std::vector<Integer>& g) {
    return sgn(HomogeneousValue(g, lo.get_num(), lo.get_den())) != sgn(HomogeneousValue(g, hi.get_num(), hi.get_den()));
  };
  if (a.defining_polynomial() == b.defining_polynomial()) return changes_sign(DefiningIntegers(a));
  const std::vector<Integer> pa = DefiningIntegers(a), pb = DefiningIntegers(b);
  if (CertainlyCoprime(pa, pb)) return false;
  DOB_RETURN_IF_ERROR(deadline.Check("a comparison of algebraic numbers"));
  const Polynomial g = Gcd(a.defining_polynomial(), b.defining_polynomial());
  DOB_RETURN_IF_ERROR(deadline.Check("a comparison of algebraic numbers"));
  return g.degree() >= 1 && changes_sign(PrimitiveIntegerCoefficients(g));
}

// -1, 0, +1 as the rational x is <, =, > the irrational y: y's polynomial changes sign only at
// y inside y's interval.
int CompareRationalTo(const Rational& x, const AlgebraicNumber& y) {
  if (x <= y.lower()) return -1;
  if (x >= y.upper()) return 1;
  const std::vector<Integer> p = DefiningIntegers(y);
  const int at_x = sgn(HomogeneousValue(p, x.get_num(), x.get_den()));
  if (at_x == 0) return 0;
  // The sign at y's lower end holds from there up to y.
  return at_x == sgn(HomogeneousValue(p, y.lower().get_num(), y.lower().get_den())) ? -1 : 1;
}

// -1, 0, +1 as a <, =, > b when that needs no refinement: both rational, the intervals apart
// (an irrational number lies strictly inside its interval, so touching ends part them), or one
// rational. nullopt for two irrational numbers whose intervals overlap.
std::optional<int> CompareAsIs(const AlgebraicNumber& a, const AlgebraicNumber& b) {
  if (a.is_rational() && b.is_rational()) {
    const int c = cmp(a.lower(), b.lower());
    return (c > 0) - (c < 0);
  }
  if (a.upper() <= b.lower()) return -1;
  if (b.upper() <= a.lower()) return 1;
  if (a.is_rational()) return CompareRationalTo(a.lower(), b);
  if (b.is_rational()) return -CompareRationalTo(b.lower(), a);
  return std::nullopt;
}

// Compare() on numbers it may narrow in place (their values do not change): equal ones are
// recognised by SameNumber, distinct ones parted by refining both.
StatusOr<int> CompareInPlace(AlgebraicNumber& a, AlgebraicNumber& b, const Deadline& deadline) {
  if (std::optional<int> c = CompareAsIs(a, b)) return *c;
  DOB_ASSIGN_OR_RETURN(const bool same, SameNumber(a, b, deadline));
  if (same) return 0;
  std::optional<int> c;
  while (!(c = CompareAsIs(a, b))) {
    for (AlgebraicNumber* x : {&a, &b}) {
      if (!x->is_rational()) DOB_RETURN_IF_ERROR(x->RefineToWidth((x->upper() - x->lower()) / 4, deadline));
    }
  }
  return *c;
}

}  // namespace

struct RootIsolationCache::Impl {
  std::map<std::vector<Integer>, std::vector<AlgebraicNumber>> positive_roots;
};
RootIsolationCache::RootIsolationCache() : impl_(std::make_unique<Impl>()) {}
RootIsolationCache::~RootIsolationCache() = default;

StatusOr<PositiveRootSet> IsolatePositiveRoots(const std::vector<Polynomial>& polynomials, RootIsolationCache* cache,
                                               const Deadline& deadline) {
  std::vector<const Polynomial*> pointers;
  pointers.reserve(polynomials.size());
  for (const auto& p : polynomials) pointers.push_back(&p);
  return IsolatePositiveRoots(pointers, cache, deadline);
}

StatusOr<PositiveRootSet> IsolatePositiveRoots(const std::vector<const Polynomial*>& polynomials, RootIsolationCache* cache,
                                               const Deadline& deadline) {
  constexpr const char* kStage = "the isolation of critical bandwidths";
  try {
    // Conditions repeat across Kharitonov polynomials: isolate each distinct primitive polynomial
    // once. Keyed by its primitive integer coefficients (computed once: dedup, cache, kernel).
    struct Solved {
      std::vector<Integer> key;
      std::vector<AlgebraicNumber> roots;
      std::vector<int> inputs;  // the indices of the inputs with this key
    };
    std::vector<Solved> solved;
    for (std::size_t i = 0; i < polynomials.size(); ++i) {
      const Polynomial& polynomial = *polynomials[i];
      if (polynomial.degree() < 1) continue;
      DOB_RETURN_IF_ERROR(deadline.Check(kStage));
      // Descartes' rule of signs: no sign change in the coefficients, no positive root. Most
      // leading-coefficient and constant-term conditions (and many determinants) end here.
      const int variations = SignVariations(polynomial);
      if (variations == 0) continue;
      std::vector<Integer> key = PrimitiveIntegerCoefficients(WithoutRootAtZero(polynomial));
      auto same = std::find_if(solved.begin(), solved.end(), [&](const Solved& s) { return s.key == key; });
      if (same == solved.end()) {
        std::vector<AlgebraicNumber> roots;
        const std::vector<AlgebraicNumber>* cached = nullptr;
        if (cache != nullptr) {
          auto hit = cache->impl().positive_roots.find(key);
          if (hit != cache->impl().positive_roots.end()) cached = &hit->second;
        }
        if (cached != nullptr) {
          roots = *cached;
        } else if (key.size() == 2) {
          // c1·g + c0: the root is the rational −c0/c1; no isolation needed.
          Rational root(-key[0], key[1]);
          root.canonicalize();
          if (root > 0) roots.emplace_back(root);
        } else {
          DOB_ASSIGN_OR_RETURN(roots, PositiveRootsOf(key, variations, deadline));
        }
        if (cache != nullptr && cached == nullptr) cache->impl().positive_roots.emplace(key, roots);
        solved.push_back({std::move(key), std::move(roots), {}});
        same = std::prev(solved.end());
      }
      same->inputs.push_back(static_cast<int>(i));
    }
    // One item per (polynomial, root), moved, not copied. Ordered by their intervals' lower ends,
    // which is the numbers' order once the intervals are pairwise apart: an adjacent pair whose
    // intervals still overlap (refined roots overlap only when equal or very close) is merged
    // when the numbers are equal (SameNumber) and parted by refinement when not, until none is
    // left. Every step looks at the deadline.
    struct Item {
      AlgebraicNumber value;
      std::vector<int> vanishing;
    };
    std::vector<Item> items;
    for (Solved& s : solved) {
      for (AlgebraicNumber& x : s.roots) items.push_back({std::move(x), s.inputs});
    }
    const auto apart = [](const AlgebraicNumber& a, const AlgebraicNumber& b) {
      return !(a.is_rational() && b.is_rational() && a.lower() == b.lower()) &&
             (a.upper() <= b.lower() || b.upper() <= a.lower());
    };
    for (bool resolved = false; !resolved;) {
      DOB_RETURN_IF_ERROR(deadline.Check(kStage));
      std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
        return a.value.lower() != b.value.lower() ? a.value.lower() < b.value.lower() : a.value.upper() < b.value.upper();
      });
      resolved = true;
      for (std::size_t i = 0; i + 1 < items.size();) {
        Item& a = items[i];
        Item& b = items[i + 1];
        if (apart(a.value, b.value)) {
          ++i;
          continue;
        }
        DOB_ASSIGN_OR_RETURN(const int c, CompareInPlace(a.value, b.value, deadline));
        if (c == 0) {
          // The same number: one item with both inputs, the narrower form kept; the order of the
          // rest is unchanged (a's lower end is still the least), so the pass goes on from a.
          const auto width = [](const AlgebraicNumber& x) { return Rational(x.upper() - x.lower()); };
          if (width(b.value) < width(a.value)) std::swap(a.value, b.value);
          a.vanishing.insert(a.vanishing.end(), b.vanishing.begin(), b.vanishing.end());
          items.erase(items.begin() + static_cast<std::ptrdiff_t>(i) + 1);
          continue;
        }
        // Distinct: CompareInPlace parted them only as far as it needed (a rational number may
        // still lie inside the other's interval): narrow until the intervals are apart, then sort
        // again.
        while (!apart(a.value, b.value)) {
          for (AlgebraicNumber* x : {&a.value, &b.value}) {
            if (!x->is_rational()) DOB_RETURN_IF_ERROR(x->RefineToWidth((x->upper() - x->lower()) / 4, deadline));
          }
        }
        resolved = false;
        break;
      }
    }
    PositiveRootSet out;
    for (Item& item : items) {
      std::sort(item.vanishing.begin(), item.vanishing.end());
      item.vanishing.erase(std::unique(item.vanishing.begin(), item.vanishing.end()), item.vanishing.end());
      out.roots.push_back(std::move(item.value));
      out.vanishing.push_back(std::move(item.vanishing));
    }
    for (std::size_t i = 0; i < out.roots.size(); ++i) {
      // Disjoint isolating intervals leave an open gap between consecutive roots: its simplest
      // rational (short numbers make the callers' tests cheap). Distinct roots whose intervals
      // still touch are refined until they do not.
      AlgebraicNumber& b = out.roots[i];
      if (i == 0) {
        // b > 0, never rational here
        while (b.lower() <= 0) DOB_RETURN_IF_ERROR(b.RefineToWidth((b.upper() - b.lower()) / 4, deadline));
      } else {
        AlgebraicNumber& a = out.roots[i - 1];
        while (!(a.upper() < b.lower())) {
          if (!a.is_rational()) DOB_RETURN_IF_ERROR(a.RefineToWidth((a.upper() - a.lower()) / 4, deadline));
          if (!b.is_rational()) DOB_RETURN_IF_ERROR(b.RefineToWidth((b.upper() - b.lower()) / 4, deadline));
        }
      }
      const Rational gap_low = i == 0 ? Rational(0) : out.roots[i - 1].upper();
      out.gap_samples.push_back(SimplestBetween(gap_low, out.roots[i].lower()));
    }
    if (out.roots.empty()) {
      out.gap_samples.push_back(1);
    } else {
      const Rational& top = out.roots.back().upper();
      Integer ceiling;
      mpz_fdiv_q(ceiling.get_mpz_t(), top.get_num_mpz_t(), top.get_den_mpz_t());
      out.gap_samples.push_back(Rational(ceiling + 1));
    }
    return out;
  } catch (const std::exception& e) {
    return InternalError(std::string("real-root isolation failed: ") + e.what());
  } catch (...) {
    return InternalError("real-root isolation failed");
  }
}

StatusOr<std::vector<AlgebraicNumber>> IsolateRealRoots(const Polynomial& p, const Deadline& deadline) {
  constexpr const char* kStage = "the isolation of a polynomial's real roots";
  std::vector<AlgebraicNumber> out;
  if (p.degree() < 1) return out;
  try {
    // The distinct roots are those of the square-free part (one gcd, unless a modular
    // certificate shows p and p' coprime).
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    std::vector<Integer> q = PrimitiveIntegerCoefficients(p);
    if (!CertainlyCoprime(q, IntegerDerivative(q))) q = PrimitiveIntegerCoefficients(SquareFreePart(p));
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    const bool zero = q.front() == 0;  // square-free: x at most once
    if (zero) q.erase(q.begin());
    // The positive roots of r(x) (primitive, r(0) ≠ 0), ascending.
    const auto positive = [&deadline](std::vector<Integer> r) -> StatusOr<std::vector<AlgebraicNumber>> {
      if (r.back() < 0) {
        for (auto& c : r) c = -c;
      }
      std::vector<AlgebraicNumber> roots;
      const int variations = SignChanges(r, [](const Integer& c) { return sgn(c); });
      if (variations == 0) return roots;
      if (r.size() == 2) {
        roots.emplace_back(MakeRational(-r[0], r[1]));
        return roots;
      }
      return PositiveRootsOf(r, variations, deadline);
    };
    // Negative roots: the positive roots of q(−x), reflected (an isolating interval (a, b) of
    // q(−x) is (−b, −a) of q).
    std::vector<Integer> reflected = q;
    for (std::size_t i = 1; i < reflected.size(); i += 2) reflected[i] = -reflected[i];
    DOB_ASSIGN_OR_RETURN(std::vector<AlgebraicNumber> negative, positive(reflected));
    for (auto it = negative.rbegin(); it != negative.rend(); ++it) {
      if (it->is_rational()) {
        out.emplace_back(Rational(-it->lower()));
      } else {
        out.push_back(AlgebraicNumber::FromIntegerPolynomial(q, -it->upper(), -it->lower()));
      }
    }
    if (zero) out.emplace_back(Rational(0));
    DOB_ASSIGN_OR_RETURN(std::vector<AlgebraicNumber> positives, positive(q));
    for (auto& x : positives) out.push_back(std::move(x));
    return out;
  } catch (const std::exception& e) {
    return InternalError(std::string("real-root isolation failed: ") + e.what());
  }
}

StatusOr<int> Compare(const AlgebraicNumber& a, const AlgebraicNumber& b, const Deadline& deadline) {
  if (std::optional<int> c = CompareAsIs(a, b)) return *c;
  AlgebraicNumber x = a, y = b;  // two irrational numbers with overlapping intervals: refined copies
  return CompareInPlace(x, y, deadline);
}

int Compare(const AlgebraicNumber& a, const AlgebraicNumber& b) { return Compare(a, b, Deadline::Never()).value(); }

StatusOr<int> SignAt(const Polynomial& p, const AlgebraicNumber& x, const Deadline& deadline) {
  if (x.is_rational()) return sgn(p.Evaluate(x.lower()));
  if (p.is_zero()) return 0;
  if (p.degree() == 0) return sgn(p.leading());
  // The primitive part has a positive leading coefficient: undo that sign at the end.
  const int sign = sgn(p.leading());
  const std::vector<Integer> q = PrimitiveIntegerCoefficients(p);
  // p(x) = 0 iff gcd(p, f) has x as a root (f: x's polynomial), i.e. changes sign across x's
  // interval (as in SameNumber).
  if (!CertainlyCoprime(q, DefiningIntegers(x))) {
    DOB_RETURN_IF_ERROR(deadline.Check("a sign at an algebraic number"));
    const Polynomial g = Gcd(p, x.defining_polynomial());
    DOB_RETURN_IF_ERROR(deadline.Check("a sign at an algebraic number"));
    if (g.degree() >= 1) {
      const std::vector<Integer> gi = PrimitiveIntegerCoefficients(g);
      const Rational &lo = x.lower(), &hi = x.upper();
      if (sgn(HomogeneousValue(gi, lo.get_num(), lo.get_den())) != sgn(HomogeneousValue(gi, hi.get_num(), hi.get_den()))) {
        return 0;
      }
    }
  }
  // p(x) ≠ 0: narrow x's interval until p has no root in it (Descartes' rule on the interval
  // says 0); p's sign anywhere inside is then its sign at x.
  AlgebraicNumber y = x;
  while (true) {
    DOB_ASSIGN_OR_RETURN(const int variations, VariationsOn(q, y.lower(), y.upper(), deadline));
    if (variations == 0) {
      const Rational middle = (y.lower() + y.upper()) / 2;
      return sign * sgn(HomogeneousValue(q, middle.get_num(), middle.get_den()));
    }
    DOB_RETURN_IF_ERROR(y.RefineToWidth((y.upper() - y.lower()) / 4, deadline));
    if (y.is_rational()) return sign * sgn(HomogeneousValue(q, y.lower().get_num(), y.lower().get_den()));
  }
}

int SignAt(const Polynomial& p, const AlgebraicNumber& x) { return SignAt(p, x, Deadline::Never()).value(); }

}  // namespace dob
