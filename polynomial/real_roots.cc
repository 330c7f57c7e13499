// The one place that talks to CGAL's algebraic kernel. Keep it small: every CGAL header
// costs seconds of compile time and hundreds of MB of compiler memory.
#include "polynomial/real_roots.h"

#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpz.h>

#include <algorithm>
#include <map>
#include <exception>
#include <numeric>
#include <optional>

namespace dob {
namespace {

using Kernel = CGAL::Algebraic_kernel_d_1<CGAL::Gmpz>;
using KPolynomial = Kernel::Polynomial_1;
using KReal = Kernel::Algebraic_real_1;
using KBound = Kernel::Bound;

// One kernel per thread: its function objects are cheap, but nothing is shared across threads.
Kernel& ThreadKernel() {
  thread_local Kernel kernel;
  return kernel;
}

KPolynomial ToKernel(const Polynomial& p) {
  std::vector<CGAL::Gmpz> c;
  for (const auto& n : PrimitiveIntegerCoefficients(p)) c.emplace_back(n.get_mpz_t());
  return KPolynomial(c.begin(), c.end());
}

Rational FromBound(const KBound& b) { return Rational(b.mpq()); }

AlgebraicNumber FromKernel(const KReal& r) {
  Rational lower = FromBound(r.low()), upper = FromBound(r.high());
  if (lower == upper) return AlgebraicNumber(lower);
  // The kernel's defining polynomial comes from its square-free factorisation.
  const KPolynomial& p = r.polynomial();
  std::vector<Integer> a;
  a.reserve(static_cast<std::size_t>(p.degree()) + 1);
  for (int k = 0; k <= p.degree(); ++k) a.emplace_back(p[k].mpz());
  return AlgebraicNumber::FromIntegerPolynomial(std::move(a), std::move(lower), std::move(upper));
}

KReal ToKernel(const AlgebraicNumber& x) {
  if (x.is_rational()) return KReal(KBound(x.lower().get_mpq_t()));
  return KReal(ToKernel(x.defining_polynomial()), KBound(x.lower().get_mpq_t()), KBound(x.upper().get_mpq_t()));
}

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

void RefineFound(AlgebraicNumber& x) {
  if (x.is_rational()) return;
  // Never finer than 2^-46 of the root itself (positive roots: |x| > lower): that is what the
  // double-precision bracket certifies in one step, and enough to tell roots apart.
  Rational width = std::max(Rational(x.upper() - x.lower()), Rational(4 * abs(x.lower())));  // 2^-46·|lower| = 4·|lower|·2^-48
  mpq_div_2exp(width.get_mpq_t(), width.get_mpq_t(), kRefinedBits);
  x.RefineToWidth(width);
  x.RecogniseRational();  // rational roots (the usual ones have small denominators) come back rational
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
// the caller asks CGAL then. For the small degrees of Kharitonov conditions this is a few
// dozen integer operations per point, where CGAL's Descartes spends ~10× more.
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

// Up to this degree a square-free polynomial's positive roots are isolated by its Sturm
// sequence (SturmPositiveRoots) before CGAL is asked: the integer remainders stay short there.
constexpr std::size_t kSturmMaxDegree = 6;

// The positive roots of one primitive integer polynomial of degree ≥ 2 without a root at 0,
// ascending, refined. A quadratic with two sign variations is settled by its discriminant.
// Otherwise, with p square-free (a modular certificate that p and p' are coprime): one sign
// variation means exactly one positive root, isolated by (0, Cauchy bound); up to degree
// kSturmMaxDegree the Sturm sequence counts and isolates them. Only what is left (p not shown
// square-free, higher degrees, roots the bisection could not part) goes to CGAL's kernel,
// which isolates all real roots (told when p is known to be square-free, which skips its own
// square-free factorisation); the positive ones are kept.
std::vector<AlgebraicNumber> PositiveRootsOf(const std::vector<Integer>& key, int sign_variations) {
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
    for (auto& x : out) RefineFound(x);
    return out;
  }
  const bool square_free = CertainlyCoprime(key, IntegerDerivative(key));
  std::optional<std::vector<AlgebraicNumber>> sturm;
  if (sign_variations == 1 && square_free) {
    out.push_back(AlgebraicNumber::FromIntegerPolynomial(key, Rational(0), Rational(RootBound(key))));
  } else if (square_free && key.size() <= kSturmMaxDegree + 1 && (sturm = SturmPositiveRoots(key))) {
    out = std::move(*sturm);
  } else {
    Kernel& kernel = ThreadKernel();
    std::vector<CGAL::Gmpz> c;
    c.reserve(key.size());
    for (const auto& n : key) c.emplace_back(n.get_mpz_t());
    std::vector<KReal> roots;
    kernel.solve_1_object()(KPolynomial(c.begin(), c.end()), square_free, std::back_inserter(roots));
    const KReal zero(0);
    for (const auto& r : roots) {
      // 0 is not a root (the caller divided it out): an interval on one side of it decides.
      const bool positive = r.low() >= 0 ? true : r.high() <= 0 ? false : kernel.compare_1_object()(r, zero) == CGAL::LARGER;
      if (positive) out.push_back(FromKernel(r));
    }
  }
  for (auto& x : out) RefineFound(x);
  return out;
}

// -1, 0, +1 as a <, =, > b; the intervals decide unless they overlap.
int CompareRefined(const AlgebraicNumber& a, const AlgebraicNumber& b) {
  if (a.upper() < b.lower()) return -1;
  if (b.upper() < a.lower()) return 1;
  return Compare(a, b);
}

}  // namespace

struct RootIsolationCache::Impl {
  std::map<std::vector<Integer>, std::vector<AlgebraicNumber>> positive_roots;
};
RootIsolationCache::RootIsolationCache() : impl_(std::make_unique<Impl>()) {}
RootIsolationCache::~RootIsolationCache() = default;

StatusOr<PositiveRootSet> IsolatePositiveRoots(const std::vector<Polynomial>& polynomials, RootIsolationCache* cache) {
  std::vector<const Polynomial*> pointers;
  pointers.reserve(polynomials.size());
  for (const auto& p : polynomials) pointers.push_back(&p);
  return IsolatePositiveRoots(pointers, cache);
}

StatusOr<PositiveRootSet> IsolatePositiveRoots(const std::vector<const Polynomial*>& polynomials, RootIsolationCache* cache) {
  try {
    // Conditions repeat across Kharitonov polynomials: isolate each distinct primitive polynomial
    // once. Keyed by its primitive integer coefficients (computed once: dedup, cache, kernel).
    struct Solved {
      std::vector<Integer> key;
      std::vector<AlgebraicNumber> roots;
    };
    std::vector<Solved> solved;
    struct Found {
      std::size_t solved, root;  // solved[solved].roots[root]; the same pair is the same number
      int index;
    };
    std::vector<Found> found;
    for (std::size_t i = 0; i < polynomials.size(); ++i) {
      const Polynomial& polynomial = *polynomials[i];
      if (polynomial.degree() < 1) continue;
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
          roots = PositiveRootsOf(key, variations);
        }
        if (cache != nullptr && cached == nullptr) cache->impl().positive_roots.emplace(key, roots);
        solved.push_back({std::move(key), std::move(roots)});
        same = std::prev(solved.end());
      }
      // `solved` may grow below: address its entries by position.
      const std::size_t s = static_cast<std::size_t>(same - solved.begin());
      for (std::size_t r = 0; r < solved[s].roots.size(); ++r) found.push_back({s, r, static_cast<int>(i)});
    }
    const auto value = [&solved](const Found& f) -> const AlgebraicNumber& { return solved[f.solved].roots[f.root]; };
    std::stable_sort(found.begin(), found.end(), [&](const Found& a, const Found& b) {
      return a.solved == b.solved ? a.root < b.root : CompareRefined(value(a), value(b)) < 0;
    });
    PositiveRootSet out;
    const Found* last = nullptr;  // the entry the last distinct root came from (moved from there)
    for (const auto& f : found) {
      const bool same = last != nullptr && (last->solved == f.solved ? last->root == f.root
                                                                      : CompareRefined(out.roots.back(), value(f)) == 0);
      if (same) {
        auto& v = out.vanishing.back();
        if (std::find(v.begin(), v.end(), f.index) == v.end()) v.push_back(f.index);
        continue;
      }
      // Each (polynomial, root) pair is one distinct root, taken once: moved, not copied.
      out.roots.push_back(std::move(solved[f.solved].roots[f.root]));
      out.vanishing.push_back({f.index});
      last = &f;
    }
    for (std::size_t i = 0; i < out.roots.size(); ++i) {
      // Disjoint isolating intervals leave an open gap between consecutive roots: its simplest
      // rational (short numbers make the callers' tests cheap). Distinct roots whose intervals
      // still touch are refined until they do not.
      AlgebraicNumber& b = out.roots[i];
      if (i == 0) {
        while (b.lower() <= 0) b.RefineToWidth((b.upper() - b.lower()) / 4);  // b > 0, never rational here
      } else {
        AlgebraicNumber& a = out.roots[i - 1];
        while (!(a.upper() < b.lower())) {
          if (!a.is_rational()) a.RefineToWidth((a.upper() - a.lower()) / 4);
          if (!b.is_rational()) b.RefineToWidth((b.upper() - b.lower()) / 4);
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
    for (auto& v : out.vanishing) std::sort(v.begin(), v.end());
    return out;
  } catch (const std::exception& e) {
    return InternalError(std::string("real-root isolation failed: ") + e.what());
  } catch (...) {
    return InternalError("real-root isolation failed");
  }
}

StatusOr<std::vector<AlgebraicNumber>> IsolateRealRoots(const Polynomial& p) {
  try {
    std::vector<AlgebraicNumber> out;
    if (p.degree() < 1) return out;
    std::vector<KReal> roots;
    ThreadKernel().solve_1_object()(ToKernel(p), false, std::back_inserter(roots));
    for (const auto& r : roots) out.push_back(FromKernel(r));
    return out;
  } catch (const std::exception& e) {
    return InternalError(std::string("real-root isolation failed: ") + e.what());
  }
}

int Compare(const AlgebraicNumber& a, const AlgebraicNumber& b) {
  if (a.is_rational() && b.is_rational()) {
    int c = cmp(a.lower(), b.lower());
    return (c > 0) - (c < 0);
  }
  if (a.upper() < b.lower()) return -1;
  if (b.upper() < a.lower()) return 1;
  return static_cast<int>(ThreadKernel().compare_1_object()(ToKernel(a), ToKernel(b)));
}

int SignAt(const Polynomial& p, const AlgebraicNumber& x) {
  if (x.is_rational()) return sgn(p.Evaluate(x.lower()));
  if (p.is_zero()) return 0;
  // ToKernel takes the primitive part, whose leading coefficient is positive: undo that sign.
  return sgn(p.leading()) * static_cast<int>(ThreadKernel().sign_at_1_object()(ToKernel(p), ToKernel(x)));
}

}  // namespace dob
