// The one place that talks to CGAL's algebraic kernel. Keep it small: every CGAL header
// costs seconds of compile time and hundreds of MB of compiler memory.
#include "polynomial/real_roots.h"

#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpz.h>

#include <algorithm>
#include <map>
#include <exception>
#include <numeric>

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
  int changes = 0, last = 0;
  for (const auto& c : p.coefficients()) {
    const int s = sgn(c);
    if (s == 0) continue;
    if (last != 0 && s != last) ++changes;
    last = s;
  }
  return changes;
}

// p / g0^j for the largest j: a root at 0 is not positive, and the rest isolates faster.
Polynomial WithoutRootAtZero(const Polynomial& p) {
  const std::vector<Rational>& a = p.coefficients();
  std::size_t j = 0;
  while (j < a.size() && a[j] == 0) ++j;
  if (j == 0) return p;
  return Polynomial(std::vector<Rational>(a.begin() + static_cast<std::ptrdiff_t>(j), a.end()));
}

}  // namespace

struct RootIsolationCache::Impl {
  std::map<std::vector<Integer>, std::vector<KReal>> positive_roots;
};
RootIsolationCache::RootIsolationCache() : impl_(std::make_unique<Impl>()) {}
RootIsolationCache::~RootIsolationCache() = default;

StatusOr<PositiveRootSet> IsolatePositiveRoots(const std::vector<Polynomial>& polynomials, RootIsolationCache* cache) {
  try {
    Kernel& kernel = ThreadKernel();
    auto solve = kernel.solve_1_object();
    auto compare = kernel.compare_1_object();
    struct Found {
      KReal value;
      int index;
    };
    std::vector<Found> found;
    const KReal zero(0);
    // Conditions repeat across Kharitonov polynomials: isolate each distinct primitive polynomial
    // once. Keyed by its primitive integer coefficients (computed once: dedup, cache, kernel).
    std::vector<std::pair<std::vector<Integer>, std::vector<KReal>>> solved;
    for (std::size_t i = 0; i < polynomials.size(); ++i) {
      if (polynomials[i].degree() < 1) continue;
      // Descartes' rule of signs: no sign change in the coefficients, no positive root. Most
      // leading-coefficient and constant-term conditions (and many determinants) end here.
      if (SignVariations(polynomials[i]) == 0) continue;
      std::vector<Integer> key = PrimitiveIntegerCoefficients(WithoutRootAtZero(polynomials[i]));
      auto same = std::find_if(solved.begin(), solved.end(), [&](const auto& s) { return s.first == key; });
      if (same == solved.end() && cache != nullptr) {
        auto hit = cache->impl().positive_roots.find(key);
        if (hit != cache->impl().positive_roots.end()) {
          solved.emplace_back(std::move(key), hit->second);
          same = std::prev(solved.end());
        }
      }
      if (same == solved.end()) {
        std::vector<KReal> roots, positive;
        if (key.size() == 2) {
          // c1·g + c0: the root is the rational −c0/c1; no isolation needed.
          Rational root(-key[0], key[1]);
          root.canonicalize();
          if (root > 0) positive.emplace_back(KBound(root.get_mpq_t()));
        } else {
          std::vector<CGAL::Gmpz> c;
          c.reserve(key.size());
          for (const auto& n : key) c.emplace_back(n.get_mpz_t());
          solve(KPolynomial(c.begin(), c.end()), false, std::back_inserter(roots));
        }
        for (auto& r : roots) {
          if (compare(r, zero) == CGAL::LARGER) positive.push_back(r);
        }
        if (cache != nullptr) cache->impl().positive_roots.emplace(key, positive);
        solved.emplace_back(std::move(key), std::move(positive));
        same = std::prev(solved.end());
      }
      for (const auto& r : same->second) found.push_back({r, static_cast<int>(i)});
    }
    std::sort(found.begin(), found.end(),
              [&](const Found& a, const Found& b) { return compare(a.value, b.value) == CGAL::SMALLER; });
    PositiveRootSet out;
    std::vector<KReal> distinct;
    for (auto& f : found) {
      if (!distinct.empty() && compare(distinct.back(), f.value) == CGAL::EQUAL) {
        auto& v = out.vanishing.back();
        if (std::find(v.begin(), v.end(), f.index) == v.end()) v.push_back(f.index);
        continue;
      }
      distinct.push_back(f.value);
      out.vanishing.push_back({f.index});
    }
    auto between = kernel.bound_between_1_object();
    KReal previous = zero;
    for (const auto& r : distinct) {
      // Disjoint isolating intervals leave an open gap (prev.high, r.low) between the roots:
      // its simplest rational, without CGAL's refinement and comparison machinery.
      const Rational gap_low = FromBound(previous.high()), gap_high = FromBound(r.low());
      out.gap_samples.push_back(gap_low < gap_high ? SimplestBetween(gap_low, gap_high) : FromBound(between(previous, r)));
      previous = r;
    }
    if (distinct.empty()) {
      out.gap_samples.push_back(1);
    } else {
      Rational top = FromBound(distinct.back().high());
      Integer ceiling;
      mpz_fdiv_q(ceiling.get_mpz_t(), top.get_num_mpz_t(), top.get_den_mpz_t());
      out.gap_samples.push_back(Rational(ceiling + 1));
    }
    for (auto& v : out.vanishing) std::sort(v.begin(), v.end());
    for (const auto& r : distinct) out.roots.push_back(FromKernel(r));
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
